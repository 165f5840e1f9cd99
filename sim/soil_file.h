/* soil_file.h - soil files (assets/soils/<name>.json): loaded, validated, overridden by name. */
#ifndef ROVERLAB_SIM_SOIL_FILE_H
#define ROVERLAB_SIM_SOIL_FILE_H
#include <stddef.h>

#include "soil_plugin.h"

typedef struct SimSoilFile {
  char name[64];
  char file[512];
  char model[64];      /* the soil model (plugin name) the file asks for, e.g. "bekker_wong" */
  TerraSoil soil;      /* SI values; struct_size set */
} SimSoilFile;

/* loads and validates a soil file. returns 0, or -1 with err "file: JSON path: value:
 * expected ..." (missing/unreadable file, malformed JSON, unknown keys, wrong types, missing
 * required values or sources, out-of-range values). */
int sim_soil_file_load(const char *path, SimSoilFile *out, char *err, size_t err_size);
/* the same, with the failure's SimStatus in *status (may be NULL; SIM_OK on success) */
int sim_soil_file_load_status(const char *path, SimSoilFile *out, int *status, char *err,
                              size_t err_size);
/* the same from text in memory; `name` stands for the file in messages. */
int sim_soil_file_load_text(const char *name, const char *text, size_t len, SimSoilFile *out,
                            char *err, size_t err_size);

/* sets the soil parameter `name` (the file's key, e.g. "kphi", "phi_deg", "n") to value, with
 * the file's units and the same range checks. returns 1 when applied, 0 when name is not a
 * soil parameter, -1 with err on an invalid value. */
int sim_soil_file_set(SimSoilFile *s, const char *name, double value, char *err, size_t err_size);

/* the names sim_soil_file_set accepts, NULL-terminated */
const char *const *sim_soil_file_param_names(void);

#endif
