# heed_net: wire and log. ZeroMQ and protobuf are PRIVATE: no .pb.h in a public header.
file(GLOB_RECURSE HEED_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/*.proto)
heed_library(heed_net net)
if(HEED_PROTOS)
  target_sources(heed_net PRIVATE ${HEED_PROTOS})
  protobuf_generate(TARGET heed_net LANGUAGE cpp
    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/proto
    PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
  target_include_directories(heed_net PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/gen)
endif()
target_link_libraries(heed_net PUBLIC heed_core PRIVATE protobuf::libprotobuf PkgConfig::ZMQ PkgConfig::ZSTD)
