// Binary form of the contact graph, stored beside the blocking store in project files.
#pragma once

#include "unbolt/gpu/contact_graph.h"

#include <cstdint>
#include <span>
#include <vector>

namespace unbolt::gpu {

std::vector<std::uint8_t> serializeContacts(const ContactGraph& graph);
// Throws StoreFormatError (blocking_store.h) on truncated or corrupt data.
ContactGraph deserializeContacts(std::span<const std::uint8_t> bytes);

}  // namespace unbolt::gpu
