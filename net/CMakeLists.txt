# heed_net: wire and log. ZeroMQ and protobuf are PRIVATE: no .pb.h in a public header.
# The .proto files are compiled with net/proto as the only root, so their descriptor names
# ("heed/v1/common.proto") match their imports (CMake 3.25's protobuf_generate adds the
# source dir first, which would name them "proto/heed/...").
file(GLOB_RECURSE HEED_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/*.proto)
heed_library(heed_net net)
set(HEED_PROTO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/proto)
set(HEED_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(HEED_PROTO_SRCS)
foreach(proto ${HEED_PROTOS})
  file(RELATIVE_PATH rel ${HEED_PROTO_ROOT} ${proto})
  string(REGEX REPLACE "\\.proto$" "" stem ${rel})
  add_custom_command(
    OUTPUT ${HEED_PROTO_OUT}/${stem}.pb.cc ${HEED_PROTO_OUT}/${stem}.pb.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${HEED_PROTO_OUT}
    COMMAND protobuf::protoc --cpp_out ${HEED_PROTO_OUT} -I ${HEED_PROTO_ROOT} ${proto}
    DEPENDS ${proto} protobuf::protoc
    COMMENT "protoc ${rel}" VERBATIM)
  list(APPEND HEED_PROTO_SRCS ${HEED_PROTO_OUT}/${stem}.pb.cc)
endforeach()
if(HEED_PROTO_SRCS)
  target_sources(heed_net PRIVATE ${HEED_PROTO_SRCS})
  target_include_directories(heed_net PRIVATE ${HEED_PROTO_OUT})
endif()
find_package(ZLIB REQUIRED)  # crc32 for MCAP
target_link_libraries(heed_net PUBLIC heed_core
  PRIVATE protobuf::libprotobuf PkgConfig::ZMQ PkgConfig::ZSTD ZLIB::ZLIB)
