/* path.c - where a file named by a user or in another file is: a name or a path, relative to
 * the file that names it. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "sim.h"

int sim_path_is_name(const char *s) {
  size_t n = strlen(s);
  return !(strchr(s, '/') || (n > 5 && strcmp(s + n - 5, ".json") == 0));
}

int sim_path_resolve(const char *name, const char *file, const char *assets_dir,
                     const char *kind, char *out, size_t size) {
  /* a name: the asset file of that kind */
  int n;
  if (kind && sim_path_is_name(name)) {
    n = snprintf(out, size, "%s/%s/%s.json", assets_dir ? assets_dir : ".", kind, name);
    return access(out, R_OK) == 0 ? (n < 0 ? 0 : n) : -1;
  }
  /* a path: absolute, or relative to the folder of the file that names it */
  const char *slash = file ? strrchr(file, '/') : NULL;
  if (name[0] == '/' || !slash) n = snprintf(out, size, "%s", name);
  else n = snprintf(out, size, "%.*s/%s", (int)(slash - file), file, name);
  return n < 0 ? 0 : n;
}
