/* CRC-16/MCRF4XX (the X.25 / CCITT CRC, reflected, init 0xFFFF, no final
 * xor): check value 0x6F91 for "123456789". On AVR it is avr-libc's
 * _crc_ccitt_update; elsewhere the same bitwise algorithm. */
#ifndef PERCEPT_LINK_CRC16_H
#define PERCEPT_LINK_CRC16_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PL_CRC16_INIT 0xFFFFu

uint16_t pl_crc16_update(uint16_t crc, uint8_t byte);
uint16_t pl_crc16(const uint8_t *data, size_t len);

#ifdef __cplusplus
}
#endif

#endif
