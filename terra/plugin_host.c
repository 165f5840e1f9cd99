/* plugin_host.c - loading soil-contact plugins by name, with the ABI checks. */
#define _GNU_SOURCE /* dladdr: where the library holding this code lies */
#include "plugin_host.h"

#include <dirent.h>
#include <dlfcn.h>
#include <sys/stat.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int terra_plugin_installed_dir(char *buf, size_t buf_size) {
  Dl_info info;
  if (!dladdr((void *)&terra_plugin_installed_dir, &info) || !info.dli_fname) return -1;
  const char *slash = strrchr(info.dli_fname, '/');
  if (!slash) return -1;
  int n = snprintf(buf, buf_size, "%.*s/roverlab/plugins", (int)(slash - info.dli_fname),
                   info.dli_fname);
  struct stat st;
  if (n < 0 || (size_t)n >= buf_size || stat(buf, &st) || !S_ISDIR(st.st_mode)) return -1;
  return 0;
}

int terra_plugin_search_path(const char *builtin, char *buf, size_t buf_size, const char **dirs,
                             int max) {
  /* without a folder of the caller's, the one installed beside the library */
  char installed[4096];
  if (!builtin && terra_plugin_installed_dir(installed, sizeof installed) == 0) builtin = installed;
  int n = 0;
  size_t used = 0;
  const char *env = getenv("ROVERLAB_PLUGIN_PATH");
  if (env && *env) {
    snprintf(buf, buf_size, "%s", env);
    used = strlen(buf) + 1;
    char *save = NULL;
    for (char *tok = strtok_r(buf, ":", &save); tok && n < max - 2; tok = strtok_r(NULL, ":", &save))
      if (*tok) dirs[n++] = tok;
  }
  if (builtin && n < max - 1 && used + strlen(builtin) + 1 <= buf_size) {
    memcpy(buf + used, builtin, strlen(builtin) + 1);
    dirs[n++] = buf + used;
  }
  dirs[n] = NULL;
  return n;
}

/* checks what a plugin exports; returns NULL or the reason it is refused */
static const char *check_model(const TerraSoilModel *m, char *why, size_t size) {
  if (!m) return "its entry point returned NULL";
  if (m->abi_version < TERRA_SOIL_ABI_OLDEST || m->abi_version > TERRA_SOIL_ABI_VERSION) {
    snprintf(why, size, "ABI version %u, this roverlab speaks version %u (and loads plugins "
             "of versions %u to %u; rebuild the plugin against this soil_plugin.h)",
             (unsigned)m->abi_version, TERRA_SOIL_ABI_VERSION, TERRA_SOIL_ABI_OLDEST,
             TERRA_SOIL_ABI_VERSION);
    return why;
  }
  /* the fields of its version: a version-1 plugin ends at slice */
  size_t need = m->abi_version >= 2 ? offsetof(TerraSoilModel, reset) + sizeof m->reset
                                     : offsetof(TerraSoilModel, slice) + sizeof m->slice;
  if (m->struct_size < need) {
    snprintf(why, size, "struct_size %u, expected at least %zu for ABI version %u",
             (unsigned)m->struct_size, need, (unsigned)m->abi_version);
    return why;
  }
  if (terra_model_state_size(m) > TERRA_MODEL_STATE_MAX) {
    snprintf(why, size, "it asks for %u bytes of state per wheel, at most %u",
             (unsigned)m->state_size, TERRA_MODEL_STATE_MAX);
    return why;
  }
  if (!m->name || !*m->name) return "it has no name";
  if (!(m->flags & TERRA_MODEL_RIGID) && !m->slice) return "it has no slice function";
  if (m->nparam < 0 || m->nparam > TERRA_MODEL_MAX_PARAM || (m->nparam > 0 && !m->param)) {
    snprintf(why, size, "%d parameters, expected 0..%d with a table", (int)m->nparam,
             TERRA_MODEL_MAX_PARAM);
    return why;
  }
  for (int i = 0; i < m->nparam; i++) {
    const TerraParamInfo *p = &m->param[i];
    if (!p->name || !(p->lo <= p->dflt && p->dflt <= p->hi)) {
      snprintf(why, size, "parameter %d has no name or a default outside its bounds", i);
      return why;
    }
  }
  return NULL;
}

static int open_file(TerraPlugin *tm, const char *path, char *why, size_t size) {
  memset(tm, 0, sizeof *tm);
  void *dl = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!dl) {
    const char *e = dlerror();
    snprintf(why, size, "%s", e ? e : "dlopen failed");
    return -1;
  }
  TerraSoilModelEntry entry;
  void *sym = dlsym(dl, TERRA_SOIL_MODEL_ENTRY);
  memcpy(&entry, &sym, sizeof entry);
  if (!sym) {
    snprintf(why, size, "no %s() in it: not a roverlab soil plugin", TERRA_SOIL_MODEL_ENTRY);
    dlclose(dl);
    return -1;
  }
  const TerraSoilModel *m = entry();
  char buf[256];
  const char *bad = check_model(m, buf, sizeof buf);
  if (bad) {
    snprintf(why, size, "refused: %s", bad);
    dlclose(dl);
    return -1;
  }
  tm->dl = dl;
  tm->m = m;
  snprintf(tm->path, sizeof tm->path, "%s", path);
  return 0;
}

int terra_plugin_open(TerraPlugin *tm, const char *name, const char *const *dirs, char *err,
                      size_t err_size) {
  memset(tm, 0, sizeof *tm);
  if (!name || !*name || strchr(name, '/') || strlen(name) > 64) {
    snprintf(err, err_size, "soil model \"%s\": expected a plugin name", name ? name : "");
    return -1;
  }
  char tried[1024] = "";
  size_t tl = 0;
  for (int i = 0; dirs && dirs[i]; i++) {
    char path[600];
    snprintf(path, sizeof path, "%s/%s.so", dirs[i], name);
    FILE *f = fopen(path, "rb");
    if (!f) {
      tl += (size_t)snprintf(tried + tl, tl < sizeof tried ? sizeof tried - tl : 0, "%s%s",
                             tl ? ", " : "", dirs[i]);
      if (tl >= sizeof tried) tl = sizeof tried - 1;
      continue;
    }
    fclose(f);
    char why[512];
    if (open_file(tm, path, why, sizeof why)) {
      snprintf(err, err_size, "soil model \"%s\": %s: %s", name, path, why);
      return -1;
    }
    if (strcmp(tm->m->name, name) != 0) {
      snprintf(err, err_size, "soil model \"%s\": %s: it calls itself \"%s\"", name, path,
               tm->m->name);
      terra_plugin_close(tm);
      return -1;
    }
    return 0;
  }
  snprintf(err, err_size, "soil model \"%s\": expected a plugin %s.so in the plugin folders "
           "(searched: %s; add folders with ROVERLAB_PLUGIN_PATH)", name, name,
           tl ? tried : "none");
  return -1;
}

void terra_plugin_close(TerraPlugin *tm) {
  if (tm->dl) dlclose(tm->dl);
  memset(tm, 0, sizeof *tm);
}

static int cmp_str(const void *a, const void *b) {
  return strcmp(*(const char *const *)a, *(const char *const *)b);
}

int terra_plugin_list(const char *const *dirs, TerraPluginListFn cb, void *ud) {
  enum { MAXN = 256 };
  char *seen[MAXN];
  int nseen = 0, count = 0;
  for (int i = 0; dirs && dirs[i]; i++) {
    DIR *d = opendir(dirs[i]);
    if (!d) continue;
    char *names[MAXN];
    int nn = 0;
    struct dirent *e;
    while ((e = readdir(d)) && nn < MAXN) {
      size_t L = strlen(e->d_name);
      if (L > 3 && strcmp(e->d_name + L - 3, ".so") == 0) names[nn++] = strdup(e->d_name);
    }
    closedir(d);
    qsort(names, (size_t)nn, sizeof names[0], cmp_str);
    for (int k = 0; k < nn; k++) {
      names[k][strlen(names[k]) - 3] = 0;
      int dup = 0;
      for (int s = 0; s < nseen; s++) dup |= strcmp(seen[s], names[k]) == 0;
      if (dup || nseen >= MAXN) {
        free(names[k]);
        continue;
      }
      seen[nseen++] = names[k];
      char path[600], why[512];
      snprintf(path, sizeof path, "%s/%s.so", dirs[i], names[k]);
      TerraPlugin tm;
      if (open_file(&tm, path, why, sizeof why)) {
        cb(ud, names[k], path, NULL, why);
      } else {
        cb(ud, names[k], path, tm.m, NULL);
        terra_plugin_close(&tm);
      }
      count++;
    }
  }
  for (int s = 0; s < nseen; s++) free(seen[s]);
  return count;
}

int terra_model_param_index(const TerraSoilModel *m, const char *name) {
  for (int i = 0; i < m->nparam; i++)
    if (strcmp(m->param[i].name, name) == 0) return i;
  return -1;
}

void terra_model_param_defaults(const TerraSoilModel *m, double *values) {
  for (int i = 0; i < m->nparam; i++) values[i] = m->param[i].dflt;
}

/* the version-2 fields, when the plugin has them */
static int has_state_hooks(const TerraSoilModel *m) {
  return m->abi_version >= 2 && m->struct_size >= offsetof(TerraSoilModel, reset) + sizeof m->reset;
}

uint32_t terra_model_state_size(const TerraSoilModel *m) {
  return has_state_hooks(m) ? m->state_size : 0;
}

void terra_model_state_init(const TerraSoilModel *m, void *state, const TerraSoil *soil,
                            const double *param) {
  uint32_t n = terra_model_state_size(m);
  if (!n) return;
  memset(state, 0, n);
  if (m->init) m->init(state, soil, param);
}

void terra_model_state_reset(const TerraSoilModel *m, void *state, const TerraSoil *soil,
                             const double *param) {
  if (!terra_model_state_size(m)) return;
  if (m->reset) m->reset(state, soil, param);
  else terra_model_state_init(m, state, soil, param);
}
