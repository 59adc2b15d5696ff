# This is a specification definition file for the LTLMoP toolkit.
# Format details are described at the beginning of each section below.
# gr1x test: locative phrases; realizable


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
beep, 1

CompileOptions:
convexify: True
parser: structured
fastslow: False
decompose: True
use_region_bit_encoding: True

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
plaza.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)



======== SPECIFICATION ========

RegionMapping: # Mapping between region names and their decomposed counterparts


Spec: # Specification in structured English
Robot starts in east with false
Group gaps is between west and east, near east
Do beep if and only if you are in any gaps
Always not within 30 from west
Visit east
Visit between east and west
