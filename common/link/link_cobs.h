/* Consistent Overhead Byte Stuffing: encodes bytes so that the encoded form
 * has no 0x00, which then delimits frames on the wire. */
#ifndef PERCEPT_LINK_COBS_H
#define PERCEPT_LINK_COBS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bytes needed to encode `len` bytes (without the 0x00 delimiter). */
#define PL_COBS_MAX_ENCODED(len) ((len) + (len) / 254u + 1u)

/* Encodes `len` bytes of `in` into `out` (room for PL_COBS_MAX_ENCODED(len));
 * returns the encoded length. No delimiter is written. */
size_t pl_cobs_encode(const uint8_t *in, size_t len, uint8_t *out);

/* Decodes `len` encoded bytes (no delimiter) into `out` (room for `cap`);
 * returns the decoded length, or -1 if the input is not valid COBS (a 0x00
 * byte, a code running past the end) or does not fit. */
int pl_cobs_decode(const uint8_t *in, size_t len, uint8_t *out, size_t cap);

#ifdef __cplusplus
}
#endif

#endif
