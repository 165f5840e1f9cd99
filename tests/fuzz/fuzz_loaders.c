/* fuzz_loaders.c - libFuzzer target for the rover, scenario and soil loaders: any bytes must give
 * either a loaded model or NULL with a one-line message, never a crash, leak or overrun.
 *
 *   clang -g -O1 -fsanitize=fuzzer,address,undefined -D_DEFAULT_SOURCE -std=c11 \
 *     tests/fuzz/fuzz_loaders.c sim/(*).c terra/(*).c -I sim -I terra -I/usr/include/cjson \
 *     -lode -lcjson -lmatheval -lm
 * (tests/fuzz/run_fuzz.sh does this and runs it on tests/fuzz/corpus.) */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim.h"
#include "soil_file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* the message must be NUL-terminated inside the buffer and not empty; with
 * FUZZ_ONE_LINE=1 in the environment it must also be one line (a JSON key or string holding
 * "\n" is echoed verbatim today, so this is off by default to let the fuzzer look for crashes) */
static void check_message(const char *err, size_t size) {
  static int one_line = -1;
  if (one_line < 0) {
    const char *e = getenv("FUZZ_ONE_LINE");
    one_line = e && *e == '1';
  }
  size_t n = strnlen(err, size);
  if (n == size) {
    fprintf(stderr, "fuzz_loaders: the error message is not NUL-terminated\n");
    abort();
  }
  if (n == 0) {
    fprintf(stderr, "fuzz_loaders: NULL returned with an empty error message\n");
    abort();
  }
  if (one_line && memchr(err, '\n', n)) {
    fprintf(stderr, "fuzz_loaders: the error message has a newline: %s\n", err);
    abort();
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  /* a heap copy of exactly `size` bytes, not NUL-terminated, so that reads past the end are
   * caught by AddressSanitizer */
  char *text = malloc(size ? size : 1);
  if (!text) return 0;
  if (size) memcpy(text, data, size);

  char err[1024];
  /* one override a rover or scenario may declare, as --set would pass it */
  SimOverride ovr[1];
  snprintf(ovr[0].name, sizeof ovr[0].name, "%s", "wheel_radius");
  ovr[0].value = 0.15;

  err[0] = 0;
  SimRover *r = sim_rover_load_text("fuzz.json", text, size, NULL, 0, err, sizeof err);
  if (r) {
    (void)sim_rover_mass(r);
    sim_rover_free(r);
  } else {
    check_message(err, sizeof err);
  }

  err[0] = 0;
  int used[1] = {0};
  SimScenario *s = sim_scenario_load_text("fuzz.json", text, size, ovr, 1, used, err, sizeof err);
  if (s) sim_scenario_free(s);
  else check_message(err, sizeof err);

  err[0] = 0;
  SimSoilFile soil;
  if (sim_soil_file_load_text("fuzz.json", text, size, &soil, err, sizeof err) == 0) {
    if (sim_soil_file_set(&soil, "phi_deg", 30, err, sizeof err) < 0)
      check_message(err, sizeof err);
  } else {
    check_message(err, sizeof err);
  }

  free(text);
  return 0;
}
