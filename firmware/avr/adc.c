#include "adc.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "fw_config.h"
#include "median.h"
#include "timer1.h"

/* One slot more than the rounds used: the round being filled. */
#define SLOTS (FW_MEDIAN_ROUNDS + 1u)
static volatile uint16_t samples[SLOTS][PL_IR_CHANNELS];
static volatile uint8_t round_index, channel;
static volatile uint16_t rounds;
static volatile uint32_t round_end_us;

static void start(uint8_t ch) {
  ADMUX = (uint8_t)(_BV(REFS0) | ch); /* AVCC reference */
  ADCSRA |= _BV(ADSC);
}

void adc_init(void) {
  DIDR0 = 0x1F; /* digital inputs off on ADC0..4 */
  ADCSRA = _BV(ADEN) | _BV(ADIE) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0); /* clk/128 */
  channel = 0;
  start(0);
}

ISR(ADC_vect) {
  samples[round_index][channel] = ADC;
  if (++channel == PL_IR_CHANNELS) {
    channel = 0;
    round_end_us = clock_us();
    if (rounds < 0xFFFFu) ++rounds; /* saturates: only "how many, up to 5" matters */
    if (++round_index == SLOTS) round_index = 0;
  }
  start(channel);
}

uint16_t adc_snapshot(uint16_t out[PL_IR_CHANNELS], uint32_t *t_round_us) {
  uint16_t copy[SLOTS][PL_IR_CHANNELS];
  uint16_t column[FW_MEDIAN_ROUNDS];
  uint16_t n;
  uint8_t r, c, kept;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    /* the slot being filled is copied too, but left out below */
    for (r = 0; r < SLOTS; ++r)
      for (c = 0; c < PL_IR_CHANNELS; ++c) copy[r][c] = samples[r][c];
    n = rounds;
    r = round_index;
    *t_round_us = round_end_us;
  }
  kept = n < FW_MEDIAN_ROUNDS ? (uint8_t)n : (uint8_t)FW_MEDIAN_ROUNDS;
  for (c = 0; c < PL_IR_CHANNELS; ++c) {
    uint8_t k;
    for (k = 0; k < kept; ++k) {
      /* rounds before the one in progress (index r), newest first */
      const uint8_t idx = (uint8_t)((r + SLOTS - 1u - k) % SLOTS);
      column[k] = copy[idx][c];
    }
    out[c] = kept ? fw_median(column, kept) : 0;
  }
  return n;
}
