# The landmark schema is compiled in from resources/landmarks.
file(READ ${PROJECT_SOURCE_DIR}/resources/landmarks/mien-face-25.json MIEN_BUILTIN_SCHEMA_JSON)
configure_file(builtin_schema.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/transfer/builtin_schema.h @ONLY)
find_package(OpenMP REQUIRED)
mien_core_module(transfer
  SOURCES landmark_schema.cpp align.cpp displacement_field.cpp pair_landmarks.cpp map_to_target.cpp neighbour_order.cpp
          refine.cpp refine_eigen.cpp fit.cpp openings.cpp copy_expressions.cpp target_readout.cpp self_check.cpp suggest_landmarks.cpp expression_clip.cpp transfer_stage.cpp
          head_pose.cpp nonrigid_register.cpp auto_landmarks.cpp
  DEPS mien::spatial
  PRIVATE_DEPS nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
target_include_directories(mien_core_transfer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Ceres lives in one file (docs/architecture.md, Layers): the refine's Ceres solve, built when Ceres was found.
if(MIEN_HAVE_CERES)
  target_sources(mien_core_transfer PRIVATE refine_ceres.cpp)
  target_link_libraries(mien_core_transfer PRIVATE Ceres::ceres)
endif()
