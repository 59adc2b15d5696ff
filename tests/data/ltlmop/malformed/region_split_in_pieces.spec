# gr1x malformed-input corpus: see tests/ltlmop_malformed_test.cpp
======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
radio, 1
pick_up, 1
camera, 0

CompileOptions:
decompose: True

Customs: # List of custom propositions
carrying

RegionFile: # Relative path of region description file
../no_boundary.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
fire, 1
person, 1
alarm, 0

======== SPECIFICATION ========

RegionMapping:
porch = p1, p2
hall = p3
kitchen = p4
garden = p5
others =

Spec: # Specification in structured English
Visit porch
