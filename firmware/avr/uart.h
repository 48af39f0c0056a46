/* USART0 at 115200 baud (U2X), interrupt-driven receive and transmit rings. */
#ifndef PERCEPT_FW_UART_H
#define PERCEPT_FW_UART_H

#include <stdbool.h>
#include <stdint.h>

void uart_init(void);
/* Next received byte, or -1 when none is waiting. */
int16_t uart_read(void);
/* Queues all `n` bytes, or none if they do not fit (returns false). */
bool uart_write(const uint8_t *data, uint8_t n);
/* Bytes lost because the receive ring was full. */
uint16_t uart_rx_overruns(void);

#endif
