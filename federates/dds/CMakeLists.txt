# skyfed_dds: the federate harness (participant + profiles, typed endpoints, ports, stores,
# step-protocol client, federate registry, in-process transport).
add_library(skyfed_dds STATIC participant.cpp endpoints.cpp ports.cpp registry.cpp protocol.cpp
                              runtime.cpp thread_id.cpp)
target_include_directories(skyfed_dds PUBLIC ${SKYFED_SOURCE_DIR}/federates)
target_link_libraries(skyfed_dds PUBLIC skyfed_core skyfed_idl fastrtps fastcdr CLI11::CLI11
                                        Threads::Threads ${CMAKE_DL_LIBS})
