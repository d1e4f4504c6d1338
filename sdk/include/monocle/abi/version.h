/* monocle agent ABI: versioning, growth and export macros.
 *
 * The ABI generation is part of the entry point's name (see entry.h), so a
 * host never calls into a plugin built for an incompatible generation by
 * accident. Within one generation a revision may only add members at the end
 * of a struct that starts with `struct_size`: monocle_frame, monocle_result,
 * monocle_message, monocle_host, monocle_agent_descriptor and
 * monocle_agent_api. `struct_size` is sizeof() the struct as the side that
 * filled it was compiled, so it tells the other side which trailing members
 * it knows about:
 *   - the reader reads only the members `struct_size` covers (test with
 *     MONOCLE_STRUCT_HAS) and takes the rest as zero / NULL;
 *   - the writer of a struct the other side owns (the result) writes only
 *     the members the owner's `struct_size` covers;
 *   - `struct_size` is never below the revision-1 size (sizes.h).
 * A new member must start at or after the struct's previous sizeof(), not in
 * its tail padding (the older side's `struct_size` counts the padding): add
 * an explicit padding member first when the alignment would not. Every other
 * struct (monocle_image_view, monocle_rect, monocle_named_value,
 * monocle_param_decl, monocle_param_value) has no `struct_size`, is embedded
 * or passed in arrays, and is frozen: a later revision adds members to the
 * struct that contains it instead. */
#ifndef MONOCLE_ABI_VERSION_H
#define MONOCLE_ABI_VERSION_H

#include <stddef.h>
#include <stdint.h>

/* The ABI revision this header describes. The host offers a [min, max] range
 * of revisions it speaks; the plugin answers with one inside that range. */
#define MONOCLE_ABI_VERSION 4u
/* What each revision added (a host or plugin may speak any from 1 up):
 *   1  the first published revision
 *   2  monocle_frame: camera, danger, speed; monocle_result: distance,
 *      focus of expansion, free-space boundary (camera.h)
 *   3  monocle_host: state_dir (a folder where the agent keeps what it
 *      learnt across runs)
 *   4  monocle_agent_descriptor: reads (what the agent reads of a frame);
 *      monocle_frame: small_gray, small_factor (derived once by the host);
 *      `image` may be GRAY8 when no agent reads colour */

/* The bytes from the start of `type` up to the end of `member`: the smallest
 * struct_size that covers `member`. */
#ifdef __cplusplus
#define MONOCLE_SIZE_THROUGH(type, member) (offsetof(type, member) + sizeof(type::member))
#else
#define MONOCLE_SIZE_THROUGH(type, member) (offsetof(type, member) + sizeof(((type*)0)->member))
#endif

/* Non-zero when the struct at `ptr` (of a growable `type`, starting with
 * struct_size) was filled by a side that knows `member`. `ptr` must not be
 * NULL. A member it does not cover must not be read (nor written). */
#define MONOCLE_STRUCT_HAS(ptr, type, member) \
  ((ptr)->struct_size >= MONOCLE_SIZE_THROUGH(type, member))

#if defined(_WIN32)
#define MONOCLE_EXPORT __declspec(dllexport)
#else
#define MONOCLE_EXPORT __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
#define MONOCLE_EXTERN_C extern "C"
#define MONOCLE_NOEXCEPT noexcept
#else
#define MONOCLE_EXTERN_C
#define MONOCLE_NOEXCEPT
#endif

#endif /* MONOCLE_ABI_VERSION_H */
