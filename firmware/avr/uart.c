#include "uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#define RX_SIZE 64u  /* powers of two */
#define TX_SIZE 128u

static volatile uint8_t rx_buf[RX_SIZE], tx_buf[TX_SIZE];
static volatile uint8_t rx_head, rx_tail, tx_head, tx_tail;
static volatile uint16_t rx_overruns;

void uart_init(void) {
  /* 16 MHz, U2X: UBRR = 16 -> 117647 baud (-2.1%, the Arduino choice) */
  UCSR0A = _BV(U2X0);
  UBRR0 = 16;
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00); /* 8N1 */
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

ISR(USART_RX_vect) {
  const uint8_t byte = UDR0;
  const uint8_t next = (uint8_t)((rx_head + 1u) & (RX_SIZE - 1u));
  if (next == rx_tail) {
    ++rx_overruns;
    return;
  }
  rx_buf[rx_head] = byte;
  rx_head = next;
}

ISR(USART_UDRE_vect) {
  if (tx_head == tx_tail) {
    UCSR0B &= (uint8_t)~_BV(UDRIE0);
    return;
  }
  UDR0 = tx_buf[tx_tail];
  tx_tail = (uint8_t)((tx_tail + 1u) & (TX_SIZE - 1u));
}

int16_t uart_read(void) {
  uint8_t byte;
  if (rx_head == rx_tail) return -1;
  byte = rx_buf[rx_tail];
  rx_tail = (uint8_t)((rx_tail + 1u) & (RX_SIZE - 1u));
  return byte;
}

bool uart_write(const uint8_t *data, uint8_t n) {
  uint8_t i, free_bytes;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    free_bytes = (uint8_t)((tx_tail - tx_head - 1u) & (TX_SIZE - 1u));
  }
  if (n > free_bytes) return false;
  for (i = 0; i < n; ++i) {
    tx_buf[tx_head] = data[i];
    tx_head = (uint8_t)((tx_head + 1u) & (TX_SIZE - 1u));
  }
  UCSR0B |= _BV(UDRIE0);
  return true;
}

uint16_t uart_rx_overruns(void) {
  uint16_t n;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { n = rx_overruns; }
  return n;
}
