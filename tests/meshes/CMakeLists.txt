# tests/meshes: test executables of this module (blue_add_test(...)).
# H4: isosurface of density grids and STL export.
blue_add_test(NAME test_meshes_export
  SOURCES isosurface/density_isosurface.test.cpp io/write_stl.test.cpp
  LIBS blue::meshes)
# H3: reading, checks and repair (CGAL), primitives.
blue_add_test(NAME test_meshes
  SOURCES io/read_mesh.test.cpp io/format_precheck.test.cpp cgal/mesh_checks.test.cpp primitives/primitives.test.cpp
  LIBS blue::meshes minizip)
