/* Servo arithmetic: angle -> pulse width, limits and the slew-rate limit.
 * Integer only (no floating point on the AVR). */
#ifndef PERCEPT_FW_SERVO_MATH_H
#define PERCEPT_FW_SERVO_MATH_H

#include <stdint.h>

#include "link_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Pulse in us for an angle in 0.01 degree, clamped to the pulse limits. */
uint16_t fw_servo_pulse_us(int16_t cdeg, const pl_config *cfg);

/* Largest change per servo period, in 1/256 us, for the slew limit;
 * 0 means no limit. */
uint32_t fw_servo_max_step_q8(const pl_config *cfg);

/* Moves `pos_q8` (pulse in 1/256 us) toward `target_us` by at most
 * `max_step_q8` (0: jump); returns the new position. */
uint32_t fw_servo_step_q8(uint32_t pos_q8, uint16_t target_us, uint32_t max_step_q8);

/* true if the configuration is usable (else NACK). */
int fw_config_valid(const pl_config *cfg);

#ifdef __cplusplus
}
#endif

#endif
