#include "timer1.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#define TICKS_PER_US 2u /* prescaler 8 at 16 MHz */
#define TOP 39999u      /* 20 ms */

static volatile uint32_t overflows;
static volatile bool period_elapsed;

void timer1_init(uint16_t pan_us, uint16_t tilt_us) {
  DDRB |= _BV(PB1) | _BV(PB2); /* D9, D10 */
  /* TOP and compare values first, then start the clock (the other order
   * makes simavr's timer overflow every few cycles). */
  ICR1 = TOP;
  OCR1A = (uint16_t)(pan_us * TICKS_PER_US);
  OCR1B = (uint16_t)(tilt_us * TICKS_PER_US);
  TCNT1 = 0;
  TIMSK1 = _BV(TOIE1);
  /* fast PWM, TOP = ICR1 (mode 14), non-inverting on A and B, clk/8 */
  TCCR1A = _BV(COM1A1) | _BV(COM1B1) | _BV(WGM11);
  TCCR1B = _BV(WGM13) | _BV(WGM12) | _BV(CS11);
}

void timer1_set_pulses(uint16_t pan_us, uint16_t tilt_us) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    OCR1A = (uint16_t)(pan_us * TICKS_PER_US);
    OCR1B = (uint16_t)(tilt_us * TICKS_PER_US);
  }
}

ISR(TIMER1_OVF_vect) {
  ++overflows;
  period_elapsed = true;
}

uint32_t clock_us(void) {
  uint32_t ovf;
  uint16_t ticks;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    ovf = overflows;
    ticks = TCNT1;
    if ((TIFR1 & _BV(TOV1)) && ticks < TOP / 2u) ++ovf; /* overflow not yet serviced */
  }
  return ovf * 20000u + ticks / TICKS_PER_US;
}

bool timer1_period_elapsed(void) {
  bool e;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    e = period_elapsed;
    period_elapsed = false;
  }
  return e;
}
