# Primitives in double precision, and exact (CGAL) certificate predicates behind a
# double-in / verdict-out interface: CGAL headers stay inside geometry/src/exact.
cellfly_library(geometry)
target_link_libraries(cellfly_geometry PUBLIC Eigen3::Eigen)

find_package(CGAL 5 REQUIRED)
target_link_libraries(cellfly_geometry PRIVATE CGAL::CGAL)
