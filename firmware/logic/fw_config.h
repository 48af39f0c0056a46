/* Firmware defaults: every setting the host can change with CONFIG, plus
 * the fixed facts of the board (Arduino Uno: ATmega328P at 16 MHz). */
#ifndef PERCEPT_FW_CONFIG_H
#define PERCEPT_FW_CONFIG_H

#define FW_VERSION_MAJOR 0
#define FW_VERSION_MINOR 1
#define FW_VERSION_PATCH 0

/* CONFIG defaults (pl_config fields). */
#define FW_DEFAULT_REPORT_HZ 50          /* SENSORS per second */
#define FW_DEFAULT_STATUS_PERIOD_DS 10   /* STATUS every 1.0 s */
#define FW_DEFAULT_FAILSAFE_MS 500       /* no valid host frame for this long -> safe pose */
#define FW_DEFAULT_SLEW_CDEG_S 0         /* no slew limit */
#define FW_DEFAULT_PULSE_MIN_US 900
#define FW_DEFAULT_PULSE_MAX_US 2100
#define FW_DEFAULT_PULSE_CENTER_US 1500  /* pulse at 0 degrees */
#define FW_DEFAULT_US_PER_10DEG 100      /* 10 us per degree: +-60 degrees in the limits */
#define FW_DEFAULT_SAFE_PAN_CDEG 0
#define FW_DEFAULT_SAFE_TILT_CDEG 0

/* Fixed. */
#define FW_SERVO_PERIOD_US 20000u  /* 50 Hz servo frame */
#define FW_MEDIAN_ROUNDS 5u        /* ADC rounds per report, median per channel */

#endif
