/* monocle agent ABI: the plugin's single exported symbol.
 *
 * A plugin is a shared library that exports exactly one function:
 *
 *   monocle_status monocle_agent_entry_v1(uint32_t host_min_abi,
 *                                         uint32_t host_max_abi,
 *                                         const monocle_agent_api** out_api);
 *
 * [host-main, once per load] The host offers the range of ABI revisions it
 * speaks; the plugin picks one inside it (normally the highest it knows) and
 * returns a static function table whose abi_version says which, or returns
 * MONOCLE_ERROR_ABI_MISMATCH and leaves *out_api NULL. The table is static
 * for as long as the library stays loaded; the host never unloads a plugin
 * during a run. The `_v1` in the name is the ABI generation: a future,
 * incompatible generation gets a new symbol name, so an old host cannot even
 * find a new plugin's entry point. */
#ifndef MONOCLE_ABI_ENTRY_H
#define MONOCLE_ABI_ENTRY_H

#include "agent.h"

#define MONOCLE_AGENT_ENTRY_SYMBOL "monocle_agent_entry_v1"

typedef monocle_status (*monocle_agent_entry_fn)(uint32_t host_min_abi, uint32_t host_max_abi,
                                                 const monocle_agent_api** out_api);

#endif /* MONOCLE_ABI_ENTRY_H */
