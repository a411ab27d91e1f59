# DCC tool checks (Blender, Khronos validator) are added below.
