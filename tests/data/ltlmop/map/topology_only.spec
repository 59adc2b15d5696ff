# This is a specification definition file for the LTLMoP toolkit.
# Format details are described at the beginning of each section below.
# gr1x test: a map with only its topology (decompose: False, as LTLMoP requires for such maps)


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)


CompileOptions:
convexify: True
parser: structured
fastslow: False
decompose: False
use_region_bit_encoding: True

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
rooms.converted.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)



======== SPECIFICATION ========

RegionMapping: # Mapping between region names and their decomposed counterparts
north = north
hub = hub
south = south
far_south = far_south

Spec: # Specification in structured English
Robot starts in north
Group rooms is north, far_south
Visit all rooms
