# meshes/io: sources of blue::meshes (target_sources(blue_meshes PRIVATE ...)).
# read_mesh: own binary/ASCII STL, OBJ, OFF and PLY readers; assimp for 3MF after our own
# PLY-header and 3MF-package checks (format_precheck, minizip).
target_sources(blue_meshes PRIVATE read_mesh.cpp ascii_stl.cpp obj.cpp off.cpp ply.cpp format_precheck.cpp)
target_link_libraries(blue_meshes PRIVATE assimp::assimp minizip)
target_sources(blue_meshes PRIVATE write_stl.cpp)  # H4: STL export
