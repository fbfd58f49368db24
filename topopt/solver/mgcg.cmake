# Multigrid-CG solvers: hex8 (owner: H7) and quad4 (H8). Included from topopt/CMakeLists.txt.
target_sources(blue_topopt PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/mgcg_hex8.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mgcg_quad4.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mg/common.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mg/hex8_kernels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mg/quad4_kernels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mg/band_cholesky.cpp)
if(TARGET OpenMP::OpenMP_CXX)
  target_link_libraries(blue_topopt PRIVATE OpenMP::OpenMP_CXX)
endif()
