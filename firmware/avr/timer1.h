/* Timer1: the two servo outputs (OC1A = D9 pan, OC1B = D10 tilt) at 50 Hz,
 * and the firmware's microsecond clock (overflows x 20 ms + count / 2). */
#ifndef PERCEPT_FW_TIMER1_H
#define PERCEPT_FW_TIMER1_H

#include <stdbool.h>
#include <stdint.h>

void timer1_init(uint16_t pan_us, uint16_t tilt_us);
/* Applies pulses from the next servo period on. */
void timer1_set_pulses(uint16_t pan_us, uint16_t tilt_us);
/* Microseconds since boot (wraps after 71.6 minutes). */
uint32_t clock_us(void);
/* true once per servo period (cleared by the call). */
bool timer1_period_elapsed(void);

#endif
