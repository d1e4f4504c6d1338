/* monocle agent ABI, generation 1: the one header a plugin includes.
 * Pure C11; also valid C++. See docs/abi.md for the full contract. */
#ifndef MONOCLE_AGENT_ABI_H
#define MONOCLE_AGENT_ABI_H

#include "abi/agent.h"
#include "abi/camera.h"
#include "abi/entry.h"
#include "abi/host.h"
#include "abi/image.h"
#include "abi/message.h"
#include "abi/params.h"
#include "abi/result.h"
#include "abi/sizes.h"
#include "abi/status.h"
#include "abi/version.h"

#endif /* MONOCLE_AGENT_ABI_H */
