# heed_robot: hardware interfaces (sim / replay / real), simulator, agents, skills, server. No Qt.
heed_library(heed_robot robot)
target_link_libraries(heed_robot PUBLIC heed_core heed_net)
