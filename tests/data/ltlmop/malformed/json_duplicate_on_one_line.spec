# gr1x malformed-input corpus: see tests/ltlmop_malformed_test.cpp
======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
radio, 1
pick_up, 1
camera, 0

CompileOptions:
decompose: False

Customs: # List of custom propositions
carrying

RegionFile: # Relative path of region description file
json_duplicate_on_one_line.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
fire, 1
person, 1
alarm, 0

======== SPECIFICATION ========

Spec: # Specification in structured English
Visit porch
