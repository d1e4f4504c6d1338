/* monocle agent ABI: the revision-1 size of every growable struct.
 *
 * The smallest struct_size either side accepts: the bytes up to the end of
 * the struct's last revision-1 member (its tail padding is not counted).
 * These never change when a struct grows, so they are spelled out from the
 * last revision-1 member, never as sizeof() of the struct. A struct_size
 * below its revision-1 size is a broken peer and is refused. */
#ifndef MONOCLE_ABI_SIZES_H
#define MONOCLE_ABI_SIZES_H

#include "agent.h"
#include "host.h"
#include "image.h"
#include "message.h"
#include "result.h"
#include "version.h"

#define MONOCLE_FRAME_SIZE_V1 MONOCLE_SIZE_THROUGH(monocle_frame, roll_deg)
#define MONOCLE_RESULT_SIZE_V1 MONOCLE_SIZE_THROUGH(monocle_result, values)
#define MONOCLE_MESSAGE_SIZE_V1 MONOCLE_SIZE_THROUGH(monocle_message, frame)
#define MONOCLE_HOST_SIZE_V1 MONOCLE_SIZE_THROUGH(monocle_host, now_ns)
#define MONOCLE_AGENT_DESCRIPTOR_SIZE_V1 MONOCLE_SIZE_THROUGH(monocle_agent_descriptor, param_count)
#define MONOCLE_AGENT_API_SIZE_V1 MONOCLE_SIZE_THROUGH(monocle_agent_api, last_error)

#endif /* MONOCLE_ABI_SIZES_H */
