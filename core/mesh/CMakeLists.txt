mien_core_module(mesh
  SOURCES polygons.cpp normals.cpp face_mesh.cpp vertex_clustering.cpp cleanup.cpp scene.cpp transform_scene.cpp decimate.cpp laplacian.cpp landmark_names.cpp subdivide.cpp
  DEPS mien::base OpenMeshCore
  PRIVATE_DEPS OpenMeshTools)
target_compile_definitions(mien_core_mesh PUBLIC _USE_MATH_DEFINES)
# What the readers call: polygons, normals, clean-up, scene checks and landmark names.
mien_fuzz_coverage(mien_core_mesh SOURCES polygons.cpp normals.cpp cleanup.cpp scene.cpp landmark_names.cpp)
