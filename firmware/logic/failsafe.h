/* Failsafe state machine: engaged when no valid host frame arrived for the
 * timeout; released by the next valid frame. Starts engaged (no host yet). */
#ifndef PERCEPT_FW_FAILSAFE_H
#define PERCEPT_FW_FAILSAFE_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  uint32_t last_valid_us;
  bool engaged;
  bool host_seen;
  uint16_t count; /* times engaged after a host was seen */
} fw_failsafe;

void fw_failsafe_init(fw_failsafe *f);
/* A valid host frame at `now_us`; returns true if this released the failsafe. */
bool fw_failsafe_feed(fw_failsafe *f, uint32_t now_us);
/* Checks the timeout (0 = never); returns true if the failsafe engaged now. */
bool fw_failsafe_poll(fw_failsafe *f, uint32_t now_us, uint16_t timeout_ms);

#ifdef __cplusplus
}
#endif

#endif
