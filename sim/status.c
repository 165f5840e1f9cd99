/* status.c - the names of the loaders' status codes. */
#include "sim.h"

const char *sim_status_name(SimStatus s) {
  switch (s) {
    case SIM_OK: return "ok";
    case SIM_EBADINPUT: return "bad input";
    case SIM_ENOCONVERGE: return "no convergence";
    case SIM_ENOMEM: return "out of memory";
    case SIM_EIO: return "i/o error";
  }
  return NULL;
}
