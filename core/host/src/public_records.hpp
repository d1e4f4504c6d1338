// The session's records as the public header's plain structs: what a
// program embedding the host reads (host/host.hpp), with the same values the
// decision lines and the summary of `monocle run` carry.
#ifndef MONOCLE_HOST_SRC_PUBLIC_RECORDS_HPP
#define MONOCLE_HOST_SRC_PUBLIC_RECORDS_HPP

#include "monocle/decide/decision.hpp"
#include "monocle/host/host.hpp"
#include "monocle/messages/message_space.hpp"
#include "monocle/output/run_summary.hpp"

namespace monocle::host {

Decision to_public(const FrameRecord& record);
Summary to_public(const RunSummary& summary);
Message to_public(const monocle::Message& message);

}  // namespace monocle::host

#endif
