/* percept firmware for the ATmega328P (Arduino Uno) at 16 MHz: five IR
 * sensors, two head servos and the serial link to the host. The main loop
 * (grbl style) services the UART, the report and status schedule, the
 * failsafe and the servo period, then sleeps until the next interrupt. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

#include "adc.h"
#include "fw_app.h"
#include "fw_config.h"
#include "link_protocol.h"
#include "timer1.h"
#include "uart.h"

/* Reset cause, saved before anything can clear it. */
static uint8_t reset_cause __attribute__((section(".noinit")));

void early_init(void) __attribute__((naked, used, section(".init3")));
void early_init(void) {
  /* Optiboot (the Uno's bootloader) clears MCUSR before starting us and
   * passes its old value in r2; flashed over ISP there is no bootloader and
   * MCUSR is still intact. */
  uint8_t from_bootloader;
  __asm__ volatile("mov %0, r2" : "=r"(from_bootloader));
  reset_cause = MCUSR ? MCUSR : from_bootloader;
  MCUSR = 0;
  wdt_disable();
}

static fw_app app;
static pl_decoder decoder;
static uint8_t wire[PL_MAX_WIRE];

static void send(uint8_t n) {
  if (n && !uart_write(wire, n)) ++app.tx_dropped;
}

static void send_hello(void) {
  pl_hello h;
  h.protocol_version = PL_PROTOCOL_VERSION;
  h.fw_major = FW_VERSION_MAJOR;
  h.fw_minor = FW_VERSION_MINOR;
  h.fw_patch = FW_VERSION_PATCH;
  h.reset_cause = (uint8_t)(reset_cause & 0x0F);
  send((uint8_t)pl_encode_hello(&h, fw_app_next_seq(&app), wire));
}

static void send_status(uint32_t now) {
  pl_status s;
  const pl_counters *c = &decoder.counters;
  s.t_device_us = now;
  s.rx_frames = c->frames;
  s.rx_bad_crc = c->bad_crc;
  s.rx_bad_length = c->bad_length;
  s.rx_unknown_type = c->unknown_type;
  s.rx_overflow = (uint16_t)(c->overflow + uart_rx_overruns());
  s.rx_bad_cobs = c->bad_cobs;
  s.tx_dropped = app.tx_dropped;
  s.failsafe_count = app.failsafe.count;
  s.failsafe = app.failsafe.engaged ? 1u : 0u;
  send((uint8_t)pl_encode_status(&s, fw_app_next_seq(&app), wire));
}

static void send_sensors(void) {
  pl_sensors m;
  if (adc_snapshot(m.adc, &m.t_device_us) == 0) return;
  m.pan_pulse_us = fw_app_pulse_us(&app, FW_PAN);
  m.tilt_pulse_us = fw_app_pulse_us(&app, FW_TILT);
  m.flags = app.failsafe.engaged ? PL_FLAG_FAILSAFE : 0u;
  send((uint8_t)pl_encode_sensors(&m, fw_app_next_seq(&app), wire));
}

static void apply_servos(void) {
  timer1_set_pulses(fw_app_pulse_us(&app, FW_PAN), fw_app_pulse_us(&app, FW_TILT));
  app.apply_now = false;
}

/* true if `now` has reached `deadline` (wrap-safe) */
static bool due(uint32_t now, uint32_t deadline) { return (int32_t)(now - deadline) >= 0; }

int main(void) {
  uint32_t next_report, next_status;
  fw_app_init(&app);
  pl_decoder_init(&decoder);
  timer1_init(fw_app_pulse_us(&app, FW_PAN), fw_app_pulse_us(&app, FW_TILT));
  uart_init();
  adc_init();
  set_sleep_mode(SLEEP_MODE_IDLE);
  wdt_enable(WDTO_250MS);
  sei();

  send_hello();
  next_report = clock_us();
  next_status = next_report;

  for (;;) {
    int16_t byte;
    uint32_t now;
    wdt_reset();

    while ((byte = uart_read()) >= 0) {
      pl_frame f;
      if (pl_decoder_push(&decoder, (uint8_t)byte, &f)) {
        send((uint8_t)fw_app_handle(&app, &f, clock_us(), wire));
      }
    }
    now = clock_us();
    if (fw_app_poll(&app, now)) send_status(now);
    if (app.apply_now) apply_servos();
    if (timer1_period_elapsed()) {
      fw_app_servo_period(&app);
      apply_servos();
    }
    if (due(now, next_report)) {
      next_report += 1000000u / app.cfg.report_hz;
      if (due(now, next_report)) next_report = now; /* fell behind: do not burst */
      send_sensors();
    }
    if (due(now, next_status)) {
      next_status = now + (uint32_t)app.cfg.status_period_ds * 100000u;
      send_status(now);
    }

    /* Sleep until the next interrupt (UART, ADC, Timer1 all wake us); the
     * ADC interrupt comes every ~0.1 ms, so the loop runs often enough. */
    cli();
    sleep_enable();
    sei();
    sleep_cpu();
    sleep_disable();
  }
}
