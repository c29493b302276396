#include "net/detail/descriptor_set.h"

#include <set>

#include <google/protobuf/descriptor.pb.h>

namespace heed::net::detail {

namespace {
void add(const google::protobuf::FileDescriptor* f, std::set<std::string>& seen,
         google::protobuf::FileDescriptorSet& out) {
  if (!seen.insert(f->name()).second) return;
  for (int i = 0; i < f->dependency_count(); ++i) add(f->dependency(i), seen, out);
  f->CopyTo(out.add_file());  // dependencies first, as protoc --include_imports does
}
}  // namespace

std::string fileDescriptorSet(const google::protobuf::Descriptor* message) {
  google::protobuf::FileDescriptorSet set;
  std::set<std::string> seen;
  add(message->file(), seen, set);
  return set.SerializeAsString();
}

}  // namespace heed::net::detail
