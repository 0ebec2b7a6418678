# Exact per-sequence NLP (Ipopt, NLopt), dual bounds, certificate reports, campaigns.
cellfly_library(verify)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)
target_link_libraries(cellfly_verify PUBLIC cellfly::core
                      PRIVATE PkgConfig::IPOPT NLopt::nlopt nlohmann_json::nlohmann_json)
target_compile_definitions(cellfly_verify PRIVATE CELLFLY_VERSION="${PROJECT_VERSION}")
