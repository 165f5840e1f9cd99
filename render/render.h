/* render.h - off-screen frames of live runs (OSMesa, fixed-function GL): the deformed terrain
 * coloured by soil and sinkage, stones, the rover's bodies from its rover file's shapes, a
 * camera and a text overlay; PNG files through libpng, written in a background thread while
 * the next frame is drawn; MP4 through ffmpeg. The runs are read through sim/include/view.h only.
 *
 *   RenderDef def = render_def_default();
 *   Render *r = render_create(&def, err, sizeof err);
 *   render_add_run(r, run, "exomars");
 *   RenderWriter *w = render_writer_create(r, err, sizeof err);
 *   while (sim_run_step(run) == SIM_RUNNING)
 *     if (time for a frame) { render_frame(r); render_writer_submit(w, path); }
 *   render_writer_finish(w, err, sizeof err);
 *   render_writer_free(w); render_free(r);
 *
 * Every buffer is sized at render_create and render_add_run; drawing a frame allocates
 * nothing of the module's own. One Render per thread (an OSMesa context is current in the
 * thread that drew last). */
#ifndef ROVERLAB_RENDER_H
#define ROVERLAB_RENDER_H
#include <stddef.h>

#include "sim.h"

#define RENDER_MAX_RUNS 2
#define RENDER_MIN_SIZE 16
#define RENDER_MAX_SIZE 4096

typedef enum RenderCamera {
  RENDER_CAMERA_FOLLOW = 0, /* behind and beside the rover, turning with its heading */
  RENDER_CAMERA_FIXED,      /* from the side of the terrain, the whole track in view */
  RENDER_CAMERA_ORBIT       /* circling the rover once every 24 s of simulated time */
} RenderCamera;

typedef struct RenderDef {
  int width, height;       /* pixels, RENDER_MIN_SIZE..RENDER_MAX_SIZE */
  RenderCamera camera;
  int overlay;             /* draw the text overlay (time, speed, slip, power) */
  const char *title;       /* first overlay line (scenario name...); NULL for none */
} RenderDef;

/* 1280 x 720, follow camera, overlay on */
RenderDef render_def_default(void);
/* parses a camera name ("follow", "fixed", "orbit"); 0, or -1 when unknown */
int render_camera_parse(const char *name, RenderCamera *out);

typedef struct Render Render;

/* the off-screen context and its frame buffer; NULL with err when OSMesa cannot give one */
Render *render_create(const RenderDef *def, char *err, size_t err_size);
void render_free(Render *r);

/* a run to draw (kept by pointer: it must outlive r). A second run is drawn beside the first,
 * offset to its left, on its own terrain (for comparing designs). label names it in the
 * overlay. returns 0, -1 with err (too many runs, out of memory). */
int render_add_run(Render *r, const SimRun *run, const char *label, char *err, size_t err_size);

/* draws the runs as they are now into the frame buffer */
void render_frame(Render *r);
/* the frame as top-down RGB rows (3 * width bytes each) into rgb */
void render_frame_rgb(const Render *r, unsigned char *rgb);
int render_width(const Render *r);
int render_height(const Render *r);
/* the pixel (column, row from the top) that world point p of run k fell on in the last
 * frame; returns 0, or -1 when it lies behind the camera */
int render_project(const Render *r, int k, const double p[3], double px[2]);

/* the colour run k's chassis is drawn in (RGB, 0..1), before lighting */
void render_chassis_colour(int k, float rgb[3]);

/* time spent so far [s]: drawing (GL, overlay) and updating the terrain mesh */
void render_timing(const Render *r, double *draw_s, double *terrain_s, long *frames);

/* an RGB image (top-down rows) as a PNG file: no filter, compression level 1. returns 0, -1
 * with err naming the file */
int render_png_write(const char *path, const unsigned char *rgb, int width, int height,
                     char *err, size_t err_size);

/* frames written as PNG in a background thread, two frames in flight */
typedef struct RenderWriter RenderWriter;
RenderWriter *render_writer_create(const Render *r, char *err, size_t err_size);
/* copies r's current frame and queues it for path (waits while both slots are busy).
 * returns 0, or -1 once a write has failed (render_writer_finish tells which) */
int render_writer_submit(RenderWriter *w, const char *path);
/* waits for the queued frames; returns 0, or -1 with err of the first failed write */
int render_writer_finish(RenderWriter *w, char *err, size_t err_size);
/* time the writer thread spent writing PNGs [s] */
double render_writer_seconds(const RenderWriter *w);
void render_writer_free(RenderWriter *w);

/* ffmpeg on the PATH: 1, else 0 */
int render_ffmpeg_available(void);
/* DIR/frame_%06d.png into DIR/animation.mp4 (H.264, yuv420p, crf 23) at fps; ffmpeg's
 * output goes to DIR/ffmpeg.log. returns 0, -1 with err */
int render_video_encode(const char *dir, int fps, char *err, size_t err_size);

#endif
