#include "link_crc16.h"

#ifdef __AVR__
#include <util/crc16.h>
#endif

uint16_t pl_crc16_update(uint16_t crc, uint8_t byte) {
#ifdef __AVR__
  return _crc_ccitt_update(crc, byte);
#else
  /* Same as avr-libc's documented C equivalent of _crc_ccitt_update. */
  uint8_t x = (uint8_t)(byte ^ (uint8_t)(crc & 0xFFu));
  x = (uint8_t)(x ^ (uint8_t)(x << 4));
  return (uint16_t)((((uint16_t)x << 8) | (crc >> 8)) ^ (uint8_t)(x >> 4) ^ ((uint16_t)x << 3));
#endif
}

uint16_t pl_crc16(const uint8_t *data, size_t len) {
  uint16_t crc = PL_CRC16_INIT;
  size_t i;
  for (i = 0; i < len; ++i) crc = pl_crc16_update(crc, data[i]);
  return crc;
}
