/* The firmware's behaviour without its hardware: what each host frame does,
 * the replies it gets, the servo setpoints with slew limit and failsafe.
 * main.c (AVR) feeds it frames and time and applies what it decides; the
 * host unit tests drive it directly. */
#ifndef PERCEPT_FW_APP_H
#define PERCEPT_FW_APP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "failsafe.h"
#include "link_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { FW_PAN = 0, FW_TILT = 1 };

typedef struct {
  pl_config cfg;
  int16_t setpoint_cdeg[2]; /* last SET_HEAD */
  uint32_t pos_q8[2];       /* pulse being applied, 1/256 us */
  fw_failsafe failsafe;
  uint8_t tx_seq;
  uint16_t tx_dropped;
  bool apply_now; /* pulses changed outside the servo period tick */
} fw_app;

void fw_config_defaults(pl_config *cfg);
void fw_app_init(fw_app *a);

/* A valid frame from the host at `now_us`. Writes the reply, if any, as wire
 * bytes into `out` (PL_MAX_WIRE) and returns its length. */
size_t fw_app_handle(fw_app *a, const pl_frame *f, uint32_t now_us, uint8_t *out);

/* Checks the failsafe timeout; true if it engaged just now. */
bool fw_app_poll(fw_app *a, uint32_t now_us);

/* Once per servo period: moves the pulses toward their targets at the slew
 * limit. */
void fw_app_servo_period(fw_app *a);

/* The pulse (us) being applied to a servo. */
uint16_t fw_app_pulse_us(const fw_app *a, uint8_t servo);

/* The target of a servo: the setpoint, or the safe pose under failsafe. */
uint16_t fw_app_target_us(const fw_app *a, uint8_t servo);

/* Next sequence number for a frame the firmware sends. */
uint8_t fw_app_next_seq(fw_app *a);

#ifdef __cplusplus
}
#endif

#endif
