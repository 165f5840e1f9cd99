/* plugin_host.h - the plugin host: finds soil-contact models by name, loads them with dlopen
 * and checks their ABI. The interface a plugin implements is soil_plugin.h. */
#ifndef ROVERLAB_TERRA_PLUGIN_HOST_H
#define ROVERLAB_TERRA_PLUGIN_HOST_H
#include <stddef.h>

#include "soil_plugin.h"

#define TERRA_MODEL_MAX_PARAM 16

typedef struct TerraPlugin {
  void *dl;                    /* dlopen handle */
  const TerraSoilModel *m;     /* the model the plugin exports */
  char path[512];              /* file it came from */
} TerraPlugin;

/* the plugin folder installed beside the library that holds this code: "<libdir>/roverlab/
 * plugins" next to libroverlab.so. 0, or -1 when there is none (a build tree, a static
 * link) */
int terra_plugin_installed_dir(char *buf, size_t buf_size);

/* the folders to search: those of $ROVERLAB_PLUGIN_PATH (colon-separated) first, then
 * `builtin`, or when it is NULL the installed folder (terra_plugin_installed_dir). Fills dirs
 * (at most max-1 entries, NULL-terminated), pointing into buf. returns the number of
 * folders. */
int terra_plugin_search_path(const char *builtin, char *buf, size_t buf_size, const char **dirs,
                             int max);

/* opens "<dir>/<name>.so" from the first folder that has it. returns 0, or -1 with err
 * naming what was tried and why it failed (missing, not a plugin, wrong ABI version, short
 * struct, invalid parameter table). */
int terra_plugin_open(TerraPlugin *tm, const char *name, const char *const *dirs, char *err,
                      size_t err_size);
void terra_plugin_close(TerraPlugin *tm);

/* calls cb for every "*.so" in the folders (the first of each name wins), with the model or,
 * when it cannot be loaded, NULL and the reason. Names come in sorted order per folder. */
typedef void (*TerraPluginListFn)(void *ud, const char *name, const char *path,
                                  const TerraSoilModel *m, const char *error);
int terra_plugin_list(const char *const *dirs, TerraPluginListFn cb, void *ud);

/* index of a model parameter by name, -1 if the model has none of that name */
int terra_model_param_index(const TerraSoilModel *m, const char *name);
/* the parameter defaults into values[0..nparam) */
void terra_model_param_defaults(const TerraSoilModel *m, double *values);

/* the per-wheel state a model declares [bytes]: 0 for none and for a version-1 plugin */
uint32_t terra_model_state_size(const TerraSoilModel *m);
/* a fresh wheel's state: zero-filled, then the model's init */
void terra_model_state_init(const TerraSoilModel *m, void *state, const TerraSoil *soil,
                            const double *param);
/* back to a fresh wheel's state: the model's reset, or zeros and init without one */
void terra_model_state_reset(const TerraSoilModel *m, void *state, const TerraSoil *soil,
                             const double *param);

#endif
