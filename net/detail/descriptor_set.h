#pragma once
// The MCAP protobuf profile's schema data: a FileDescriptorSet of a message's file and every
// file it imports, built at run time from the compiled-in descriptors (private to net/).
#include <string>

#include <google/protobuf/descriptor.h>

namespace heed::net::detail {

std::string fileDescriptorSet(const google::protobuf::Descriptor* message);

}  // namespace heed::net::detail
