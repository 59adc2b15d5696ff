# gr1x test spec: LTLMoP's raw LTL (parser: ltl) over house.regions; 'person' is never used.
======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
radio, 1

CompileOptions:
decompose: False
parser: ltl

RegionFile: # Relative path of region description file
house.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
fire, 1
person, 1

======== SPECIFICATION ========

Spec: # Specification in LTL
# the environment: never a fire twice in a row
[](e.fire -> next(!e.fire))
--
# the robot: patrol porch and kitchen, and radio exactly when there is a fire
[]<>(porch)
[]<>(kitchen)
[](next(e.fire) <-> next(s.radio))
