# Scenarios, the association graph, the planners and the energy model.
cellfly_library(core)
target_link_libraries(cellfly_core PUBLIC cellfly::geometry nlohmann_json::nlohmann_json)
