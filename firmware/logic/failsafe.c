#include "failsafe.h"

void fw_failsafe_init(fw_failsafe *f) {
  f->last_valid_us = 0;
  f->engaged = true;
  f->host_seen = false;
  f->count = 0;
}

bool fw_failsafe_feed(fw_failsafe *f, uint32_t now_us) {
  const bool released = f->engaged;
  f->last_valid_us = now_us;
  f->host_seen = true;
  f->engaged = false;
  return released;
}

bool fw_failsafe_poll(fw_failsafe *f, uint32_t now_us, uint16_t timeout_ms) {
  if (f->engaged || timeout_ms == 0) return false;
  /* wrap-safe: the difference of two uint32 times */
  if ((uint32_t)(now_us - f->last_valid_us) < (uint32_t)timeout_ms * 1000u) return false;
  f->engaged = true;
  ++f->count;
  return true;
}
