/* Median of a few 10-bit samples (kills the IR sensors' positive spikes). */
#ifndef PERCEPT_FW_MEDIAN_H
#define PERCEPT_FW_MEDIAN_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Median of n (1..9) values; for even n the lower middle. `v` is reordered. */
uint16_t fw_median(uint16_t *v, uint8_t n);

#ifdef __cplusplus
}
#endif

#endif
