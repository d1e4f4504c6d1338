/* monocle agent ABI: versioning and export macros.
 *
 * The ABI generation is part of the entry point's name (see entry.h), so a
 * host never calls into a plugin built for an incompatible generation by
 * accident. Within one generation, structs only grow at their end; every
 * struct starts with `struct_size` so both sides can tell which trailing
 * members the other knows about. */
#ifndef MONOCLE_ABI_VERSION_H
#define MONOCLE_ABI_VERSION_H

#include <stddef.h>
#include <stdint.h>

/* The ABI revision this header describes. The host offers a [min, max] range
 * of revisions it speaks; the plugin answers with one inside that range. */
#define MONOCLE_ABI_VERSION 1u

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
