# blue::meshes — triangle meshes: reading (assimp + a fast binary STL path), writing STL,
# checks and repair (CGAL, only in meshes/cgal/), primitives, isosurfaces of density grids.
# Knows nothing of materials or robots.
add_library(blue_meshes
  mesh.cpp weld.cpp)
add_library(blue::meshes ALIAS blue_meshes)
target_include_directories(blue_meshes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blue_meshes PUBLIC blue::core Eigen3::Eigen)
target_compile_features(blue_meshes PUBLIC cxx_std_17)
blue_warnings(blue_meshes)

add_subdirectory(io)
add_subdirectory(cgal)
add_subdirectory(primitives)
add_subdirectory(isosurface)
