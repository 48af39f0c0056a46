/* The serial link between the robot's firmware and the host: the single
 * source of truth, compiled unchanged by avr-gcc (firmware) and g++ (host).
 *
 * Wire: 115200 baud 8N1. A frame is COBS(type u8 | seq u8 | payload |
 * crc16 LE) followed by 0x00; the CRC (CRC-16/MCRF4XX) covers type, seq and
 * payload. Every multi-byte field is little-endian and packed explicitly
 * (no struct punning). Each side numbers its frames with its own seq
 * (wrapping at 256) so the receiver can count lost ones. */
#ifndef PERCEPT_LINK_PROTOCOL_H
#define PERCEPT_LINK_PROTOCOL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "link_cobs.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PL_PROTOCOL_VERSION 1u
#define PL_IR_CHANNELS 5u
#define PL_MAX_PAYLOAD 24u
/* type + seq + payload + crc */
#define PL_MAX_FRAME (2u + PL_MAX_PAYLOAD + 2u)
/* COBS-encoded frame plus its 0x00 delimiter */
#define PL_MAX_WIRE (PL_COBS_MAX_ENCODED(PL_MAX_FRAME) + 1u)

/* Message types. 0x01..0x0F device -> host, 0x10..0x1F host -> device. */
enum {
  PL_HELLO = 0x01,
  PL_SENSORS = 0x02,
  PL_STATUS = 0x03,
  PL_ACK = 0x04,
  PL_NACK = 0x05,
  PL_PONG = 0x06,
  PL_SET_HEAD = 0x10,
  PL_CONFIG = 0x11,
  PL_PING = 0x12,
  PL_HEARTBEAT = 0x13
};

/* Reset causes in HELLO (bits of the AVR's MCUSR). */
enum { PL_RESET_POWER_ON = 0x01, PL_RESET_EXTERNAL = 0x02, PL_RESET_BROWN_OUT = 0x04, PL_RESET_WATCHDOG = 0x08 };

/* NACK reasons. */
enum { PL_NACK_BAD_VALUE = 1, PL_NACK_UNSUPPORTED = 2 };

/* SENSORS flags. */
enum { PL_FLAG_FAILSAFE = 0x01 };

typedef struct {
  uint8_t protocol_version;
  uint8_t fw_major, fw_minor, fw_patch;
  uint8_t reset_cause; /* PL_RESET_* bits */
} pl_hello;

typedef struct {
  uint32_t t_device_us;             /* when the sampling round ended */
  uint16_t adc[PL_IR_CHANNELS];     /* raw 10-bit ADC, median of the round's samples */
  uint16_t pan_pulse_us, tilt_pulse_us; /* servo pulses now applied */
  uint8_t flags;                    /* PL_FLAG_* */
} pl_sensors;

typedef struct {
  uint32_t t_device_us;
  uint16_t rx_frames;      /* valid frames received */
  uint16_t rx_bad_crc, rx_bad_length, rx_unknown_type, rx_overflow, rx_bad_cobs;
  uint16_t tx_dropped;     /* frames not sent: transmit buffer full */
  uint16_t failsafe_count; /* times the failsafe engaged */
  uint8_t failsafe;        /* 1 while engaged */
} pl_status;

typedef struct {
  uint8_t type, seq; /* the frame acknowledged */
  uint8_t reason;    /* NACK only */
} pl_ack;

typedef struct {
  uint32_t nonce;       /* from PING */
  uint32_t t_device_us; /* when PING was received */
} pl_pong;

typedef struct {
  int16_t pan_cdeg, tilt_cdeg; /* absolute setpoint, 0.01 degree; pan +left, tilt +down */
} pl_set_head;

typedef struct {
  uint8_t report_hz;            /* SENSORS rate, 1..100 */
  uint8_t status_period_ds;     /* STATUS period in 0.1 s, 1..255 */
  uint16_t failsafe_timeout_ms; /* 0 disables the failsafe */
  uint16_t slew_cdeg_per_s;     /* servo slew limit; 0 = no limit */
  uint16_t pulse_min_us, pulse_max_us;  /* hard pulse limits */
  uint16_t pulse_center_us;     /* pulse at 0 degrees */
  uint16_t us_per_10deg;        /* pulse change per 10 degrees */
  int16_t safe_pan_cdeg, safe_tilt_cdeg; /* failsafe pose */
} pl_config;

typedef struct {
  uint32_t nonce;
} pl_ping;

/* A decoded, CRC-checked frame. */
typedef struct {
  uint8_t type, seq, len;
  uint8_t payload[PL_MAX_PAYLOAD];
} pl_frame;

/* Payload size of a message type, or -1 for an unknown type. */
int pl_payload_size(uint8_t type);

/* Each pl_encode_* writes a whole wire frame (COBS + 0x00) into `out`
 * (room for PL_MAX_WIRE) and returns its length. */
size_t pl_encode_hello(const pl_hello *m, uint8_t seq, uint8_t *out);
size_t pl_encode_sensors(const pl_sensors *m, uint8_t seq, uint8_t *out);
size_t pl_encode_status(const pl_status *m, uint8_t seq, uint8_t *out);
size_t pl_encode_ack(const pl_ack *m, uint8_t seq, uint8_t *out);
size_t pl_encode_nack(const pl_ack *m, uint8_t seq, uint8_t *out);
size_t pl_encode_pong(const pl_pong *m, uint8_t seq, uint8_t *out);
size_t pl_encode_set_head(const pl_set_head *m, uint8_t seq, uint8_t *out);
size_t pl_encode_config(const pl_config *m, uint8_t seq, uint8_t *out);
size_t pl_encode_ping(const pl_ping *m, uint8_t seq, uint8_t *out);
size_t pl_encode_heartbeat(uint8_t seq, uint8_t *out);
/* Any frame from raw parts (payload up to PL_MAX_PAYLOAD). */
size_t pl_encode_frame(uint8_t type, uint8_t seq, const uint8_t *payload, uint8_t len, uint8_t *out);

/* Each pl_decode_* reads a frame of its type; false if the type or length
 * does not match. */
bool pl_decode_hello(const pl_frame *f, pl_hello *m);
bool pl_decode_sensors(const pl_frame *f, pl_sensors *m);
bool pl_decode_status(const pl_frame *f, pl_status *m);
bool pl_decode_ack(const pl_frame *f, pl_ack *m); /* ACK or NACK */
bool pl_decode_pong(const pl_frame *f, pl_pong *m);
bool pl_decode_set_head(const pl_frame *f, pl_set_head *m);
bool pl_decode_config(const pl_frame *f, pl_config *m);
bool pl_decode_ping(const pl_frame *f, pl_ping *m);

/* Why a frame was rejected; counted per reason. */
typedef struct {
  uint16_t frames;       /* valid frames */
  uint16_t bad_crc;
  uint16_t bad_length;   /* shorter than type+seq+crc, or wrong payload size for its type */
  uint16_t unknown_type;
  uint16_t overflow;     /* more bytes than the largest frame before a 0x00 */
  uint16_t bad_cobs;     /* not valid COBS */
} pl_counters;

/* Incremental decoder: push bytes one at a time; it resynchronises at each
 * 0x00, so garbage costs at most the frame it hits. */
typedef struct {
  uint8_t buf[PL_MAX_WIRE];
  uint8_t len;
  bool discarding; /* overflowed: skip to the next 0x00 */
  pl_counters counters;
} pl_decoder;

void pl_decoder_init(pl_decoder *d);
/* Returns true when `byte` completes a valid frame, written to `out`. */
bool pl_decoder_push(pl_decoder *d, uint8_t byte, pl_frame *out);

#ifdef __cplusplus
}
#endif

#endif
