/* cmd_plugins.c - roverlab plugins: the soil-contact models found and their parameters. */
#include <stdio.h>
#include <string.h>

#include "common.h"
#include "plugin_host.h"

void usage_plugins(FILE *f) {
  fputs("usage: roverlab plugins\n\n"
        "Lists the soil-contact models in the plugin folders ($ROVERLAB_PLUGIN_PATH first, then\n"
        "the built-in folder) with their parameters (settable with --set name=value), and the\n"
        "plugins that cannot be loaded with the reason.\n",
        f);
}

typedef struct ListState {
  int bad;
} ListState;

static void show(void *ud, const char *name, const char *path, const TerraSoilModel *m,
                 const char *error) {
  ListState *ls = ud;
  if (!m) {
    printf("%s  (%s)\n  not loaded: %s\n\n", name, path, error);
    ls->bad++;
    return;
  }
  printf("%s  (%s, ABI %u)\n  %s\n", m->name, path, (unsigned)m->abi_version, m->summary);
  if (m->flags & TERRA_MODEL_RIGID) printf("  contact through the rigid-body solver\n");
  for (int i = 0; i < m->nparam; i++) {
    const TerraParamInfo *p = &m->param[i];
    printf("  %-14s %-5s default %-6g [%g, %g]  %s\n", p->name, p->unit, p->dflt, p->lo, p->hi,
           p->doc);
  }
  printf("\n");
}

int cmd_plugins(int argc, char **argv) {
  for (int i = 0; i < argc; i++) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage_plugins(stdout);
      return 0;
    }
    fprintf(stderr, "roverlab plugins: unexpected argument \"%s\"\n", argv[i]);
    return EXIT_BAD_INPUT;
  }
  char buf[4096];
  const char *dirs[16];
  int nd = terra_plugin_search_path(cli_plugin_builtin(), buf, sizeof buf, dirs, 16);
  printf("plugin folders:");
  for (int i = 0; i < nd; i++) printf(" %s", dirs[i]);
  printf("\n\n");
  ListState ls = {0};
  int n = terra_plugin_list(dirs, show, &ls);
  if (n == 0) {
    fprintf(stderr, "roverlab plugins: no soil models found\n");
    return 1;
  }
  return 0;
}
