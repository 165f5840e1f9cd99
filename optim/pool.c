/* pool.c - evaluation in worker processes (fork + pipes). Each worker holds a copy of the
 * evaluator's state and evaluates one design at a time; the master hands out designs in order
 * and collects results in any order. A worker that dies, or overruns the per-evaluation
 * wall-time limit and is killed, fails only the design it held and is replaced. Processes,
 * not threads: a simulation library may keep process-wide state (ODE's QuickStep does). */
#include <errno.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include "internal.h"

typedef struct Worker {
  pid_t pid;    /* 0 when not running */
  int to, from; /* request pipe (master writes), result pipe (master reads) */
  int job;      /* design index being evaluated, -1 when idle */
  double start; /* when the job was sent [s, monotonic] */
} Worker;

struct OptimPool {
  OptimEvaluator ev;
  int jobs;
  int mpi_size; /* > 1: the workers are MPI ranks (mpi.c) */
  double limit_s;
  Worker *w;
  int replaced;
  double *buf; /* nobj + ncon values (in this process) */
  char *detail;
  struct sigaction old_pipe;
};

/* the message header a worker sends before f, g, outcome and detail */
typedef struct ResultHead {
  int32_t index, rc, outlen, detlen;
} ResultHead;

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

const char *optim_status_name(OptimStatus s) {
  switch (s) {
    case OPTIM_OK: return "ok";
    case OPTIM_FAILED: return "failed";
    case OPTIM_NONFINITE: return "nonfinite";
    case OPTIM_CRASHED: return "crashed";
    case OPTIM_TIMEOUT: return "timeout";
  }
  return "?";
}

/* whole reads and writes; 0, or -1 on EOF or error */
static int read_full(int fd, void *buf, size_t n) {
  char *p = buf;
  while (n) {
    ssize_t k = read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return -1;
    p += k;
    n -= (size_t)k;
  }
  return 0;
}

static int write_full(int fd, const void *buf, size_t n) {
  const char *p = buf;
  while (n) {
    ssize_t k = write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return -1;
    p += k;
    n -= (size_t)k;
  }
  return 0;
}

/* the worker's life: read a design, evaluate it, send the result; until the master goes */
static void worker_main(const OptimEvaluator *ev, int in, int out) {
  int nvar = ev->nvar, nobj = ev->nobj, ncon = ev->ncon;
  double *x = malloc(sizeof(double) * (size_t)(nvar + nobj + ncon + 1));
  char *detail = malloc(OPTIM_DETAIL_MAX);
  char *msg = malloc(sizeof(ResultHead) + sizeof(double) * (size_t)(nobj + ncon) +
                     OPTIM_OUTCOME_MAX + OPTIM_DETAIL_MAX);
  if (!x || !detail || !msg) _exit(3);
  if (ev->worker_init && ev->worker_init(ev->ctx)) _exit(4);
  double *fg = x + nvar;
  for (;;) {
    int32_t index;
    if (read_full(in, &index, sizeof index) || read_full(in, x, sizeof(double) * (size_t)nvar))
      _exit(0);
    char outcome[OPTIM_OUTCOME_MAX] = "";
    detail[0] = 0;
    for (int j = 0; j < nobj + ncon; j++) fg[j] = NAN;
    int rc = ev->evaluate(ev->ctx, x, fg, fg + nobj, outcome, sizeof outcome, detail,
                          OPTIM_DETAIL_MAX);
    outcome[OPTIM_OUTCOME_MAX - 1] = 0;
    detail[OPTIM_DETAIL_MAX - 1] = 0;
    ResultHead h = {index, rc, (int32_t)strlen(outcome), (int32_t)strlen(detail)};
    size_t k = 0;
    memcpy(msg + k, &h, sizeof h);
    k += sizeof h;
    memcpy(msg + k, fg, sizeof(double) * (size_t)(nobj + ncon));
    k += sizeof(double) * (size_t)(nobj + ncon);
    memcpy(msg + k, outcome, (size_t)h.outlen);
    k += (size_t)h.outlen;
    memcpy(msg + k, detail, (size_t)h.detlen);
    k += (size_t)h.detlen;
    if (write_full(out, msg, k)) _exit(0);
  }
}

static void close_worker_fds(Worker *w) {
  if (w->to >= 0) close(w->to);
  if (w->from >= 0) close(w->from);
  w->to = w->from = -1;
}

/* starts worker k; 0, or -1 when fork or pipe fails */
static int start_worker(OptimPool *pool, int k) {
  int req[2], res[2];
  if (pipe(req)) return -1;
  if (pipe(res)) {
    close(req[0]);
    close(req[1]);
    return -1;
  }
  fflush(NULL); /* nothing buffered is written twice */
  pid_t pid = fork();
  if (pid < 0) {
    close(req[0]);
    close(req[1]);
    close(res[0]);
    close(res[1]);
    return -1;
  }
  if (pid == 0) {
    /* the child keeps only its own two ends */
    for (int j = 0; j < pool->jobs; j++)
      if (j != k) close_worker_fds(&pool->w[j]);
    close(req[1]);
    close(res[0]);
#ifdef __linux__
    /* a worker never outlives its master, even one killed with SIGKILL */
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() == 1) _exit(0);
#endif
    signal(SIGPIPE, SIG_DFL);
    worker_main(&pool->ev, req[0], res[1]);
    _exit(0);
  }
  close(req[0]);
  close(res[1]);
  Worker *w = &pool->w[k];
  w->pid = pid;
  w->to = req[1];
  w->from = res[0];
  w->job = -1;
  return 0;
}

/* reaps worker k (killing it first when `kill_it`), describing how it ended into reason */
static void stop_worker(OptimPool *pool, int k, int kill_it, char *reason, size_t size) {
  Worker *w = &pool->w[k];
  close_worker_fds(w);
  if (w->pid <= 0) return;
  if (kill_it) kill(w->pid, SIGKILL);
  int st = 0;
  pid_t got = 0;
  /* a worker whose pipe closed is exiting: give it two seconds, then kill it */
  for (int t = 0; t < 200; t++) {
    got = waitpid(w->pid, &st, WNOHANG);
    if (got != 0) break;
    struct timespec ts = {0, 10000000};
    nanosleep(&ts, NULL);
  }
  if (got == 0) {
    kill(w->pid, SIGKILL);
    got = waitpid(w->pid, &st, 0);
  }
  if (reason && !kill_it) {
    if (got > 0 && WIFSIGNALED(st))
      snprintf(reason, size, "worker crashed: signal %d (%s)", WTERMSIG(st), strsignal(WTERMSIG(st)));
    else if (got > 0 && WIFEXITED(st))
      snprintf(reason, size, "worker exited with status %d during the evaluation", WEXITSTATUS(st));
    else
      snprintf(reason, size, "worker lost");
  }
  w->pid = 0;
  w->job = -1;
}

OptimPool *optim_pool_create(const OptimEvaluator *ev, int jobs, double time_limit_s, char *err,
                             size_t err_size) {
  OptimPool *pool = calloc(1, sizeof *pool);
  if (!pool) {
    snprintf(err, err_size, "out of memory");
    return NULL;
  }
  pool->ev = *ev;
  pool->jobs = jobs < 0 ? 0 : jobs;
  pool->limit_s = time_limit_s;
  pool->buf = malloc(sizeof(double) * (size_t)(ev->nobj + ev->ncon + 1));
  pool->detail = malloc(OPTIM_DETAIL_MAX);
  pool->w = calloc((size_t)(pool->jobs ? pool->jobs : 1), sizeof *pool->w);
  if (!pool->buf || !pool->detail || !pool->w) {
    snprintf(err, err_size, "out of memory");
    optim_pool_free(pool);
    return NULL;
  }
  for (int k = 0; k < pool->jobs; k++) pool->w[k].to = pool->w[k].from = -1;
  if (pool->jobs == 0) {
    if (ev->worker_init && ev->worker_init(ev->ctx)) {
      snprintf(err, err_size, "the evaluator's initialisation failed");
      optim_pool_free(pool);
      return NULL;
    }
    return pool;
  }
  /* a write to a worker that died must fail, not kill the master */
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &sa, &pool->old_pipe);
  for (int k = 0; k < pool->jobs; k++)
    if (start_worker(pool, k)) {
      snprintf(err, err_size, "cannot start worker process %d (%s)", k + 1, strerror(errno));
      optim_pool_free(pool);
      return NULL;
    }
  return pool;
}

void optim_pool_free(OptimPool *pool) {
  if (!pool) return;
  if (pool->w && pool->jobs) {
    /* closing the request pipes ends the workers' loops */
    for (int k = 0; k < pool->jobs; k++)
      if (pool->w[k].to >= 0) {
        close(pool->w[k].to);
        pool->w[k].to = -1;
      }
    for (int k = 0; k < pool->jobs; k++) stop_worker(pool, k, pool->w[k].job >= 0, NULL, 0);
    sigaction(SIGPIPE, &pool->old_pipe, NULL);
  }
  free(pool->w);
  free(pool->buf);
  free(pool->detail);
  free(pool);
}

int optim_pool_replaced(const OptimPool *pool) { return pool->replaced; }

void optim_eval_check(OptimEval *e, int nobj, int ncon) {
  if (e->status != OPTIM_OK) return;
  for (int j = 0; j < nobj + ncon; j++) {
    double v = j < nobj ? e->f[j] : e->g[j - nobj];
    if (!isfinite(v) || (j >= nobj && v < 0)) {
      e->status = OPTIM_NONFINITE;
      snprintf(e->reason, sizeof e->reason, "%s %s%d = %g",
               isfinite(v) ? "negative" : "non-finite", j < nobj ? "objective " : "constraint ",
               (j < nobj ? j : j - nobj) + 1, v);
      return;
    }
  }
}

static void set_detail(OptimEval *e, const char *text, size_t len) {
  free(e->detail);
  e->detail = NULL;
  if (!len) return;
  e->detail = malloc(len + 1);
  if (!e->detail) return;
  memcpy(e->detail, text, len);
  e->detail[len] = 0;
}

/* a design whose evaluation ended without a result */
static void set_lost(const OptimPool *pool, OptimEval *e, OptimStatus st, const char *reason) {
  e->status = st;
  for (int j = 0; j < pool->ev.nobj; j++) e->f[j] = NAN;
  for (int j = 0; j < pool->ev.ncon; j++) e->g[j] = NAN;
  snprintf(e->outcome, sizeof e->outcome, "%s", optim_status_name(st));
  snprintf(e->reason, sizeof e->reason, "%s", reason);
  set_detail(e, NULL, 0);
}

static void finish(const OptimPool *pool, OptimEval *e, int rc, const char *outcome) {
  e->status = rc ? OPTIM_FAILED : OPTIM_OK;
  /* the outcome cut to fit, as snprintf's "%s" would (without its cost on every result) */
  const char *t = outcome[0] ? outcome : (rc ? "failed" : "completed");
  size_t l = strnlen(t, sizeof e->outcome - 1);
  memcpy(e->outcome, t, l);
  e->outcome[l] = 0;
  e->reason[0] = 0;
  if (rc) snprintf(e->reason, sizeof e->reason, "evaluation failed (code %d): %s", rc, e->outcome);
  optim_eval_check(e, pool->ev.nobj, pool->ev.ncon);
}

/* in this process, one after the other */
static void evaluate_here(OptimPool *pool, int n, const double *x, OptimEval *out,
                          void (*on_done)(void *, int), void *user) {
  int nvar = pool->ev.nvar, nobj = pool->ev.nobj, ncon = pool->ev.ncon;
  for (int i = 0; i < n; i++) {
    OptimEval *e = &out[i];
    char outcome[OPTIM_OUTCOME_MAX] = "";
    pool->detail[0] = 0;
    for (int j = 0; j < nobj; j++) e->f[j] = NAN;
    for (int j = 0; j < ncon; j++) e->g[j] = NAN;
    int rc = pool->ev.evaluate(pool->ev.ctx, x + (size_t)i * (size_t)nvar, e->f, e->g, outcome,
                               sizeof outcome, pool->detail, OPTIM_DETAIL_MAX);
    outcome[OPTIM_OUTCOME_MAX - 1] = 0;
    pool->detail[OPTIM_DETAIL_MAX - 1] = 0;
    set_detail(e, pool->detail, strlen(pool->detail));
    finish(pool, e, rc, outcome);
    if (on_done) on_done(user, i);
  }
}

/* sends design i to worker k; 0, or -1 when the worker is gone */
static int send_job(OptimPool *pool, int k, int i, const double *x) {
  Worker *w = &pool->w[k];
  int32_t index = i;
  int nvar = pool->ev.nvar;
  /* one write: the header and the design together */
  char msg[sizeof(int32_t) + sizeof(double) * 512];
  size_t len = sizeof index + sizeof(double) * (size_t)nvar;
  char *buf = len <= sizeof msg ? msg : malloc(len);
  if (!buf) return -1;
  memcpy(buf, &index, sizeof index);
  memcpy(buf + sizeof index, x + (size_t)i * (size_t)nvar, sizeof(double) * (size_t)nvar);
  int rc = write_full(w->to, buf, len);
  if (buf != msg) free(buf);
  if (rc) return -1;
  w->job = i;
  w->start = now_s();
  return 0;
}

/* reads worker k's result into out[]; 0, or -1 when the worker died (reason filled) */
static int receive(OptimPool *pool, int k, OptimEval *out, char *reason, size_t size) {
  Worker *w = &pool->w[k];
  int nobj = pool->ev.nobj, ncon = pool->ev.ncon;
  ResultHead h;
  if (read_full(w->from, &h, sizeof h) ||
      read_full(w->from, pool->buf, sizeof(double) * (size_t)(nobj + ncon))) {
    stop_worker(pool, k, 0, reason, size);
    return -1;
  }
  if (h.index != w->job || h.outlen < 0 || h.outlen >= OPTIM_OUTCOME_MAX || h.detlen < 0 ||
      h.detlen >= OPTIM_DETAIL_MAX) {
    stop_worker(pool, k, 1, NULL, 0);
    snprintf(reason, size, "worker sent a garbled result");
    return -1;
  }
  char outcome[OPTIM_OUTCOME_MAX] = "";
  if (read_full(w->from, outcome, (size_t)h.outlen) ||
      read_full(w->from, pool->detail, (size_t)h.detlen)) {
    stop_worker(pool, k, 0, reason, size);
    return -1;
  }
  outcome[h.outlen] = 0;
  OptimEval *e = &out[w->job];
  memcpy(e->f, pool->buf, sizeof(double) * (size_t)nobj);
  memcpy(e->g, pool->buf + nobj, sizeof(double) * (size_t)ncon);
  set_detail(e, pool->detail, (size_t)h.detlen);
  finish(pool, e, h.rc, outcome);
  w->job = -1;
  return 0;
}

#ifdef ROVERLAB_HAVE_MPI
OptimPool *optim_pool_create_mpi(const OptimEvaluator *ev, int size, char *err, size_t err_size) {
  OptimPool *pool = calloc(1, sizeof *pool);
  if (!pool) {
    snprintf(err, err_size, "out of memory");
    return NULL;
  }
  pool->ev = *ev;
  pool->mpi_size = size;
  return pool;
}
#endif

int optim_pool_evaluate(OptimPool *pool, int n, const double *x, OptimEval *out,
                        void (*on_done)(void *user, int i), void *user, char *err,
                        size_t err_size) {
#ifdef ROVERLAB_HAVE_MPI
  /* a rank evaluates in a worker process of its own, which checks the values as here */
  if (pool->mpi_size > 1)
    return optim_mpi_evaluate(pool->mpi_size, pool->ev.nvar, pool->ev.nobj, pool->ev.ncon, n, x,
                              out, on_done, user, err, err_size);
#endif
  if (pool->jobs == 0) {
    evaluate_here(pool, n, x, out, on_done, user);
    return 0;
  }
  int next = 0, done = 0, nj = pool->jobs;
  struct pollfd *pfd = malloc(sizeof *pfd * (size_t)nj);
  int *who = malloc(sizeof(int) * (size_t)nj);
  if (!pfd || !who) {
    free(pfd);
    free(who);
    snprintf(err, err_size, "out of memory");
    return -1;
  }
  int rc = 0;
  while (done < n) {
    /* hand out designs in order to idle workers, replacing dead ones */
    for (int k = 0; k < nj && next < n; k++) {
      if (pool->w[k].job >= 0) continue;
      for (int attempt = 0; attempt < 3; attempt++) {
        if (pool->w[k].pid <= 0) {
          if (start_worker(pool, k)) break;
          pool->replaced++;
        }
        if (send_job(pool, k, next, x) == 0) break;
        stop_worker(pool, k, 1, NULL, 0);
      }
      if (pool->w[k].job < 0) continue;
      next++;
    }
    int np = 0;
    double wait = -1, t = now_s();
    for (int k = 0; k < nj; k++) {
      if (pool->w[k].job < 0) continue;
      pfd[np].fd = pool->w[k].from;
      pfd[np].events = POLLIN;
      pfd[np].revents = 0;
      who[np++] = k;
      if (pool->limit_s > 0) {
        double left = pool->w[k].start + pool->limit_s - t;
        if (wait < 0 || left < wait) wait = left > 0 ? left : 0;
      }
    }
    if (np == 0) {
      snprintf(err, err_size, "no worker process can be started (%s)", strerror(errno));
      rc = -1;
      break;
    }
    int ms = wait < 0 ? -1 : (int)ceil(wait * 1000.0);
    int got = poll(pfd, (nfds_t)np, ms);
    if (got < 0 && errno != EINTR) {
      snprintf(err, err_size, "poll: %s", strerror(errno));
      rc = -1;
      break;
    }
    /* results, and workers that died */
    for (int q = 0; got > 0 && q < np; q++) {
      if (!(pfd[q].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      int k = who[q], i = pool->w[k].job;
      char reason[192];
      if (receive(pool, k, out, reason, sizeof reason) == 0) {
        done++;
        if (on_done) on_done(user, i);
      } else {
        set_lost(pool, &out[i], OPTIM_CRASHED, reason);
        done++;
        if (on_done) on_done(user, i);
      }
    }
    /* workers past the wall-time limit */
    if (pool->limit_s > 0) {
      t = now_s();
      for (int k = 0; k < nj; k++) {
        Worker *w = &pool->w[k];
        if (w->job < 0 || t - w->start < pool->limit_s) continue;
        int i = w->job;
        stop_worker(pool, k, 1, NULL, 0);
        char reason[192];
        snprintf(reason, sizeof reason, "exceeded the wall-time limit of %g s (worker killed)",
                 pool->limit_s);
        set_lost(pool, &out[i], OPTIM_TIMEOUT, reason);
        done++;
        if (on_done) on_done(user, i);
      }
    }
  }
  free(pfd);
  free(who);
  return rc;
}
