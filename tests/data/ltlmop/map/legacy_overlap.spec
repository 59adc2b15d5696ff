# gr1x test: a legacy-format map decomposed as LTLMoP does (overlap and free space)
======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)

CompileOptions:
convexify: True
parser: structured
decompose: True

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
legacy_overlap.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)

======== SPECIFICATION ========

Spec: # Specification in structured English
Visit a
Visit b
