/* The five IR sensors on ADC0..ADC4, converted one after another from the
 * ADC interrupt (each conversion started by the previous one's ISR), AVCC
 * reference, 125 kHz ADC clock: one round of five in about 0.52 ms. The
 * last FW_MEDIAN_ROUNDS complete rounds are kept. */
#ifndef PERCEPT_FW_ADC_H
#define PERCEPT_FW_ADC_H

#include <stdint.h>

#include "link_protocol.h"

void adc_init(void);
/* Median over the kept rounds for each channel, and the time the newest of
 * those rounds ended. Returns the number of rounds completed so far,
 * saturating at 65535 (0: no complete round yet). */
uint16_t adc_snapshot(uint16_t out[PL_IR_CHANNELS], uint32_t *t_round_us);

#endif
