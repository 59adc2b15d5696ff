# This is a specification definition file for the LTLMoP toolkit.
# Format details are described at the beginning of each section below.
# gr1x example: realizable patrol on a decomposed map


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
apartment.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
cleaning, 1


======== SPECIFICATION ========

RegionMapping: # Mapping between region names and their decomposed counterparts
bedroom = p7
hall = p5, p6
kitchen = p4, p6
study = p3
others = p1, p2

Spec: # Specification in structured English
# The same robot, now told that the mopping always stops again: it waits beside the hall
# and crosses it in one step when the floor is dry.
Env starts with false
Robot starts in bedroom with false

If you are sensing cleaning then do not hall
Do beep if and only if you are sensing cleaning
Infinitely often not cleaning

Visit study
Visit bedroom
