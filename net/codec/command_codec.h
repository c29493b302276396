#pragma once
// Codecs for commands and replies (heed.v1.Command / heed.v1.Reply). Pure functions,
// thread-safe; decoders never throw and refuse a command without a body or of another
// protocol version.
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "net/command.h"

namespace heed::net {

std::string encodeCommand(const Command& command);
core::Result<Command> decodeCommand(std::string_view bytes);
std::string encodeReply(const Reply& reply);
core::Result<Reply> decodeReply(std::string_view bytes);

}  // namespace heed::net
