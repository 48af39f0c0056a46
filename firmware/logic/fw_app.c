#include "fw_app.h"

#include "fw_config.h"
#include "servo_math.h"

void fw_config_defaults(pl_config *c) {
  c->report_hz = FW_DEFAULT_REPORT_HZ;
  c->status_period_ds = FW_DEFAULT_STATUS_PERIOD_DS;
  c->failsafe_timeout_ms = FW_DEFAULT_FAILSAFE_MS;
  c->slew_cdeg_per_s = FW_DEFAULT_SLEW_CDEG_S;
  c->pulse_min_us = FW_DEFAULT_PULSE_MIN_US;
  c->pulse_max_us = FW_DEFAULT_PULSE_MAX_US;
  c->pulse_center_us = FW_DEFAULT_PULSE_CENTER_US;
  c->us_per_10deg = FW_DEFAULT_US_PER_10DEG;
  c->safe_pan_cdeg = FW_DEFAULT_SAFE_PAN_CDEG;
  c->safe_tilt_cdeg = FW_DEFAULT_SAFE_TILT_CDEG;
}

uint16_t fw_app_target_us(const fw_app *a, uint8_t servo) {
  int16_t cdeg = a->setpoint_cdeg[servo];
  if (a->failsafe.engaged) cdeg = servo == FW_PAN ? a->cfg.safe_pan_cdeg : a->cfg.safe_tilt_cdeg;
  return fw_servo_pulse_us(cdeg, &a->cfg);
}

/* Without a slew limit a new target applies at once. */
static void retarget(fw_app *a) {
  uint8_t s;
  if (a->cfg.slew_cdeg_per_s != 0) return;
  for (s = 0; s < 2; ++s) a->pos_q8[s] = (uint32_t)fw_app_target_us(a, s) << 8;
  a->apply_now = true;
}

void fw_app_init(fw_app *a) {
  uint8_t s;
  fw_config_defaults(&a->cfg);
  a->setpoint_cdeg[FW_PAN] = a->cfg.safe_pan_cdeg;
  a->setpoint_cdeg[FW_TILT] = a->cfg.safe_tilt_cdeg;
  fw_failsafe_init(&a->failsafe);
  for (s = 0; s < 2; ++s) a->pos_q8[s] = (uint32_t)fw_app_target_us(a, s) << 8;
  a->tx_seq = 0;
  a->tx_dropped = 0;
  a->apply_now = true;
}

uint8_t fw_app_next_seq(fw_app *a) { return a->tx_seq++; }

static size_t reply_ack(fw_app *a, const pl_frame *f, bool ok, uint8_t reason, uint8_t *out) {
  pl_ack ack;
  ack.type = f->type;
  ack.seq = f->seq;
  ack.reason = reason;
  return ok ? pl_encode_ack(&ack, fw_app_next_seq(a), out) : pl_encode_nack(&ack, fw_app_next_seq(a), out);
}

size_t fw_app_handle(fw_app *a, const pl_frame *f, uint32_t now_us, uint8_t *out) {
  const bool released = fw_failsafe_feed(&a->failsafe, now_us);
  size_t n = 0;
  switch (f->type) {
    case PL_SET_HEAD: {
      pl_set_head h;
      if (pl_decode_set_head(f, &h)) {
        a->setpoint_cdeg[FW_PAN] = h.pan_cdeg;
        a->setpoint_cdeg[FW_TILT] = h.tilt_cdeg;
        retarget(a);
      }
      break;
    }
    case PL_CONFIG: {
      pl_config c;
      const bool ok = pl_decode_config(f, &c) && fw_config_valid(&c);
      if (ok) {
        a->cfg = c;
        retarget(a);
      }
      n = reply_ack(a, f, ok, PL_NACK_BAD_VALUE, out);
      break;
    }
    case PL_PING: {
      pl_ping p;
      pl_pong r;
      if (pl_decode_ping(f, &p)) {
        r.nonce = p.nonce;
        r.t_device_us = now_us;
        n = pl_encode_pong(&r, fw_app_next_seq(a), out);
      }
      break;
    }
    case PL_HEARTBEAT:
      break;
    default: /* a device -> host type sent to the device */
      n = reply_ack(a, f, false, PL_NACK_UNSUPPORTED, out);
      break;
  }
  if (released && f->type != PL_SET_HEAD) retarget(a);
  return n;
}

bool fw_app_poll(fw_app *a, uint32_t now_us) {
  const bool engaged = fw_failsafe_poll(&a->failsafe, now_us, a->cfg.failsafe_timeout_ms);
  if (engaged) retarget(a);
  return engaged;
}

void fw_app_servo_period(fw_app *a) {
  const uint32_t step = fw_servo_max_step_q8(&a->cfg);
  uint8_t s;
  for (s = 0; s < 2; ++s) a->pos_q8[s] = fw_servo_step_q8(a->pos_q8[s], fw_app_target_us(a, s), step);
}

uint16_t fw_app_pulse_us(const fw_app *a, uint8_t servo) {
  return (uint16_t)((a->pos_q8[servo] + 128u) >> 8);
}
