find_package(OpenEXR CONFIG REQUIRED)  # Debian's libopenexr-dev: float detail maps
find_package(PNG REQUIRED)  # Debian's libpng-dev: 16-bit and RGB detail maps
find_package(pugixml REQUIRED)  # Debian's libpugixml-dev: MeshLab's picked-points landmark files
mien_core_module(io
  SOURCES atomic_file.cpp bind_pose.cpp scene_io.cpp export_preset.cpp export_prepare.cpp scene_info.cpp landmarks_io.cpp detail_io.cpp tears_io.cpp performance_io.cpp image_io.cpp obj_format.cpp off_format.cpp gltf_format.cpp fbx_nodes.cpp fbx_format.cpp fbx_reader.cpp assimp_import.cpp
  DEPS mien::mesh mien::detail mien::tears mien::anim
  PRIVATE_DEPS assimp::assimp TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json pugixml::pugixml ZLIB::ZLIB OpenEXR::OpenEXR PNG::PNG)
mien_fuzz_coverage(mien_core_io)
