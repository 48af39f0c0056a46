#include "median.h"

uint16_t fw_median(uint16_t *v, uint8_t n) {
  uint8_t i, j;
  for (i = 1; i < n; ++i) { /* insertion sort: n is tiny */
    const uint16_t x = v[i];
    for (j = i; j > 0 && v[j - 1] > x; --j) v[j] = v[j - 1];
    v[j] = x;
  }
  return v[(uint8_t)((n - 1u) / 2u)];
}
