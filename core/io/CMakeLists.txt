mien_core_module(io
  SOURCES atomic_file.cpp scene_io.cpp scene_info.cpp landmarks_io.cpp detail_io.cpp obj_format.cpp gltf_format.cpp fbx_nodes.cpp fbx_format.cpp fbx_reader.cpp assimp_import.cpp
  DEPS mien::mesh mien::detail
  PRIVATE_DEPS assimp::assimp TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json ZLIB::ZLIB)
