#include "link_protocol.h"

#include <string.h>

#include "link_crc16.h"

/* ---- little-endian packing ---------------------------------------------- */

typedef struct {
  uint8_t *p;
  uint8_t n;
} pl_put;

static void put_u8(pl_put *w, uint8_t v) { w->p[w->n++] = v; }
static void put_u16(pl_put *w, uint16_t v) {
  put_u8(w, (uint8_t)(v & 0xFFu));
  put_u8(w, (uint8_t)(v >> 8));
}
static void put_i16(pl_put *w, int16_t v) { put_u16(w, (uint16_t)v); }
static void put_u32(pl_put *w, uint32_t v) {
  put_u16(w, (uint16_t)(v & 0xFFFFu));
  put_u16(w, (uint16_t)(v >> 16));
}

typedef struct {
  const uint8_t *p;
  uint8_t n;
} pl_get;

static uint8_t get_u8(pl_get *r) { return r->p[r->n++]; }
static uint16_t get_u16(pl_get *r) {
  const uint16_t lo = get_u8(r);
  return (uint16_t)(lo | ((uint16_t)get_u8(r) << 8));
}
static int16_t get_i16(pl_get *r) { return (int16_t)get_u16(r); }
static uint32_t get_u32(pl_get *r) {
  const uint32_t lo = get_u16(r);
  return lo | ((uint32_t)get_u16(r) << 16);
}

/* ---- frames --------------------------------------------------------------- */

int pl_payload_size(uint8_t type) {
  switch (type) {
    case PL_HELLO: return 5;
    case PL_SENSORS: return 19;
    case PL_STATUS: return 21;
    case PL_ACK: return 2;
    case PL_NACK: return 3;
    case PL_PONG: return 8;
    case PL_SET_HEAD: return 4;
    case PL_CONFIG: return 18;
    case PL_PING: return 4;
    case PL_HEARTBEAT: return 0;
    default: return -1;
  }
}

size_t pl_encode_frame(uint8_t type, uint8_t seq, const uint8_t *payload, uint8_t len, uint8_t *out) {
  uint8_t raw[PL_MAX_FRAME];
  uint16_t crc;
  size_t n;
  if (len > PL_MAX_PAYLOAD) len = PL_MAX_PAYLOAD;
  raw[0] = type;
  raw[1] = seq;
  if (len) memcpy(raw + 2, payload, len);
  crc = pl_crc16(raw, (size_t)len + 2u);
  raw[len + 2] = (uint8_t)(crc & 0xFFu);
  raw[len + 3] = (uint8_t)(crc >> 8);
  n = pl_cobs_encode(raw, (size_t)len + 4u, out);
  out[n++] = 0;
  return n;
}

size_t pl_encode_hello(const pl_hello *m, uint8_t seq, uint8_t *out) {
  uint8_t b[PL_MAX_PAYLOAD];
  pl_put w = {b, 0};
  put_u8(&w, m->protocol_version);
  put_u8(&w, m->fw_major);
  put_u8(&w, m->fw_minor);
  put_u8(&w, m->fw_patch);
  put_u8(&w, m->reset_cause);
  return pl_encode_frame(PL_HELLO, seq, b, w.n, out);
}

size_t pl_encode_sensors(const pl_sensors *m, uint8_t seq, uint8_t *out) {
  uint8_t b[PL_MAX_PAYLOAD];
  pl_put w = {b, 0};
  uint8_t i;
  put_u32(&w, m->t_device_us);
  for (i = 0; i < PL_IR_CHANNELS; ++i) put_u16(&w, m->adc[i]);
  put_u16(&w, m->pan_pulse_us);
  put_u16(&w, m->tilt_pulse_us);
  put_u8(&w, m->flags);
  return pl_encode_frame(PL_SENSORS, seq, b, w.n, out);
}

size_t pl_encode_status(const pl_status *m, uint8_t seq, uint8_t *out) {
  uint8_t b[PL_MAX_PAYLOAD];
  pl_put w = {b, 0};
  put_u32(&w, m->t_device_us);
  put_u16(&w, m->rx_frames);
  put_u16(&w, m->rx_bad_crc);
  put_u16(&w, m->rx_bad_length);
  put_u16(&w, m->rx_unknown_type);
  put_u16(&w, m->rx_overflow);
  put_u16(&w, m->rx_bad_cobs);
  put_u16(&w, m->tx_dropped);
  put_u16(&w, m->failsafe_count);
  put_u8(&w, m->failsafe);
  return pl_encode_frame(PL_STATUS, seq, b, w.n, out);
}

static size_t encode_ack(uint8_t type, const pl_ack *m, uint8_t seq, uint8_t *out) {
  uint8_t b[3];
  b[0] = m->type;
  b[1] = m->seq;
  b[2] = m->reason;
  return pl_encode_frame(type, seq, b, type == PL_ACK ? 2u : 3u, out);
}

size_t pl_encode_ack(const pl_ack *m, uint8_t seq, uint8_t *out) { return encode_ack(PL_ACK, m, seq, out); }
size_t pl_encode_nack(const pl_ack *m, uint8_t seq, uint8_t *out) { return encode_ack(PL_NACK, m, seq, out); }

size_t pl_encode_pong(const pl_pong *m, uint8_t seq, uint8_t *out) {
  uint8_t b[8];
  pl_put w = {b, 0};
  put_u32(&w, m->nonce);
  put_u32(&w, m->t_device_us);
  return pl_encode_frame(PL_PONG, seq, b, w.n, out);
}

size_t pl_encode_set_head(const pl_set_head *m, uint8_t seq, uint8_t *out) {
  uint8_t b[4];
  pl_put w = {b, 0};
  put_i16(&w, m->pan_cdeg);
  put_i16(&w, m->tilt_cdeg);
  return pl_encode_frame(PL_SET_HEAD, seq, b, w.n, out);
}

size_t pl_encode_config(const pl_config *m, uint8_t seq, uint8_t *out) {
  uint8_t b[PL_MAX_PAYLOAD];
  pl_put w = {b, 0};
  put_u8(&w, m->report_hz);
  put_u8(&w, m->status_period_ds);
  put_u16(&w, m->failsafe_timeout_ms);
  put_u16(&w, m->slew_cdeg_per_s);
  put_u16(&w, m->pulse_min_us);
  put_u16(&w, m->pulse_max_us);
  put_u16(&w, m->pulse_center_us);
  put_u16(&w, m->us_per_10deg);
  put_i16(&w, m->safe_pan_cdeg);
  put_i16(&w, m->safe_tilt_cdeg);
  return pl_encode_frame(PL_CONFIG, seq, b, w.n, out);
}

size_t pl_encode_ping(const pl_ping *m, uint8_t seq, uint8_t *out) {
  uint8_t b[4];
  pl_put w = {b, 0};
  put_u32(&w, m->nonce);
  return pl_encode_frame(PL_PING, seq, b, w.n, out);
}

size_t pl_encode_heartbeat(uint8_t seq, uint8_t *out) { return pl_encode_frame(PL_HEARTBEAT, seq, 0, 0, out); }

/* ---- decoding --------------------------------------------------------------- */

static bool check(const pl_frame *f, uint8_t type) {
  return f->type == type && (int)f->len == pl_payload_size(type);
}

bool pl_decode_hello(const pl_frame *f, pl_hello *m) {
  pl_get r = {f->payload, 0};
  if (!check(f, PL_HELLO)) return false;
  m->protocol_version = get_u8(&r);
  m->fw_major = get_u8(&r);
  m->fw_minor = get_u8(&r);
  m->fw_patch = get_u8(&r);
  m->reset_cause = get_u8(&r);
  return true;
}

bool pl_decode_sensors(const pl_frame *f, pl_sensors *m) {
  pl_get r = {f->payload, 0};
  uint8_t i;
  if (!check(f, PL_SENSORS)) return false;
  m->t_device_us = get_u32(&r);
  for (i = 0; i < PL_IR_CHANNELS; ++i) m->adc[i] = get_u16(&r);
  m->pan_pulse_us = get_u16(&r);
  m->tilt_pulse_us = get_u16(&r);
  m->flags = get_u8(&r);
  return true;
}

bool pl_decode_status(const pl_frame *f, pl_status *m) {
  pl_get r = {f->payload, 0};
  if (!check(f, PL_STATUS)) return false;
  m->t_device_us = get_u32(&r);
  m->rx_frames = get_u16(&r);
  m->rx_bad_crc = get_u16(&r);
  m->rx_bad_length = get_u16(&r);
  m->rx_unknown_type = get_u16(&r);
  m->rx_overflow = get_u16(&r);
  m->rx_bad_cobs = get_u16(&r);
  m->tx_dropped = get_u16(&r);
  m->failsafe_count = get_u16(&r);
  m->failsafe = get_u8(&r);
  return true;
}

bool pl_decode_ack(const pl_frame *f, pl_ack *m) {
  if (!check(f, PL_ACK) && !check(f, PL_NACK)) return false;
  m->type = f->payload[0];
  m->seq = f->payload[1];
  m->reason = f->type == PL_NACK ? f->payload[2] : 0;
  return true;
}

bool pl_decode_pong(const pl_frame *f, pl_pong *m) {
  pl_get r = {f->payload, 0};
  if (!check(f, PL_PONG)) return false;
  m->nonce = get_u32(&r);
  m->t_device_us = get_u32(&r);
  return true;
}

bool pl_decode_set_head(const pl_frame *f, pl_set_head *m) {
  pl_get r = {f->payload, 0};
  if (!check(f, PL_SET_HEAD)) return false;
  m->pan_cdeg = get_i16(&r);
  m->tilt_cdeg = get_i16(&r);
  return true;
}

bool pl_decode_config(const pl_frame *f, pl_config *m) {
  pl_get r = {f->payload, 0};
  if (!check(f, PL_CONFIG)) return false;
  m->report_hz = get_u8(&r);
  m->status_period_ds = get_u8(&r);
  m->failsafe_timeout_ms = get_u16(&r);
  m->slew_cdeg_per_s = get_u16(&r);
  m->pulse_min_us = get_u16(&r);
  m->pulse_max_us = get_u16(&r);
  m->pulse_center_us = get_u16(&r);
  m->us_per_10deg = get_u16(&r);
  m->safe_pan_cdeg = get_i16(&r);
  m->safe_tilt_cdeg = get_i16(&r);
  return true;
}

bool pl_decode_ping(const pl_frame *f, pl_ping *m) {
  pl_get r = {f->payload, 0};
  if (!check(f, PL_PING)) return false;
  m->nonce = get_u32(&r);
  return true;
}

/* ---- incremental decoder ------------------------------------------------------ */

void pl_decoder_init(pl_decoder *d) { memset(d, 0, sizeof *d); }

static bool finish(pl_decoder *d, pl_frame *out) {
  uint8_t raw[PL_MAX_FRAME];
  const int n = pl_cobs_decode(d->buf, d->len, raw, sizeof raw);
  uint16_t crc;
  int expected;
  if (n < 0) {
    ++d->counters.bad_cobs;
    return false;
  }
  if (n < 4) {
    ++d->counters.bad_length;
    return false;
  }
  crc = (uint16_t)(raw[n - 2] | ((uint16_t)raw[n - 1] << 8));
  if (pl_crc16(raw, (size_t)n - 2u) != crc) {
    ++d->counters.bad_crc;
    return false;
  }
  expected = pl_payload_size(raw[0]);
  if (expected < 0) {
    ++d->counters.unknown_type;
    return false;
  }
  if (expected != n - 4) {
    ++d->counters.bad_length;
    return false;
  }
  out->type = raw[0];
  out->seq = raw[1];
  out->len = (uint8_t)(n - 4);
  if (out->len) memcpy(out->payload, raw + 2, out->len);
  ++d->counters.frames;
  return true;
}

bool pl_decoder_push(pl_decoder *d, uint8_t byte, pl_frame *out) {
  bool got = false;
  if (byte != 0) {
    if (d->discarding) return false;
    if (d->len >= PL_MAX_WIRE - 1u) { /* longest COBS frame already buffered */
      ++d->counters.overflow;
      d->discarding = true;
      d->len = 0;
      return false;
    }
    d->buf[d->len++] = byte;
    return false;
  }
  if (d->len > 0 && !d->discarding) got = finish(d, out);
  d->len = 0;
  d->discarding = false;
  return got;
}
