# Scenarios, the association graph, the planners and the energy model.
cellfly_library(core)
target_link_libraries(cellfly_core PUBLIC cellfly::geometry nlohmann_json::nlohmann_json)

# PROJ: the geodetic projection and geodesics of lon/lat scenarios (core/src/geodetic).
find_package(PROJ CONFIG REQUIRED)
target_link_libraries(cellfly_core PRIVATE PROJ::proj)

# zlib: gzip-compressed OpenCelliD exports (core/src/input/compressed_text_file.cpp).
find_package(ZLIB REQUIRED)
target_link_libraries(cellfly_core PRIVATE ZLIB::ZLIB)
