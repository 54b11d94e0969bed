/*
 * imoabc/render.h - offline PNG reports: maps with Pareto paths and robot
 * trajectories, Pareto-front plots and hypervolume convergence plots.
 *
 * Outside the core. Rendering uses OSMesa (off-screen OpenGL, no display
 * needed) and libpng; link with `pkg-config --libs osmesa libpng`. Every
 * call creates its own GL context and destroys it before returning, so the
 * functions may be called from any single thread without set-up. The module
 * allocates while it renders (the pixel buffer, the GL context) and frees
 * everything before it returns; the caller still owns every input.
 *
 * Images: width_px is the image width in pixels, IMOABC_RENDER_MIN_WIDTH_PX
 * to IMOABC_RENDER_MAX_DIM_PX. The height follows from the content: a scene
 * keeps the map's aspect ratio, a plot is 3/4 of its width. RGBA buffers are
 * 4 bytes a pixel, the top row first (as PNG stores them); every pixel is
 * opaque. PNGs are 8-bit RGB. The same input gives byte-identical output.
 *
 * Errors: every function returns IMOABC_OK or a negative status and, when
 * err is not NULL, fills err (imoabc_error_t of imoabc/error.h, the
 * caller's memory; left alone on success): err->file is the file the error
 * is about (the CSV read, the PNG written) or "" when none, err->line the
 * 1-based CSV line or 0, err->reason one line of plain words;
 * imoabc_error_format gives the text to show ("file:line: reason").
 * INVAL: a NULL or out-of-range argument (zero size, an empty front, a
 * non-finite value); NOMEM: the caller's buffer is too small or an
 * allocation failed; CAPACITY: more series than IMOABC_RENDER_MAX_SERIES;
 * IO: a file cannot be written or read; PARSE: a CSV file is malformed
 * (err names file and line); STATE: OpenGL/OSMesa could not render.
 */
#ifndef IMOABC_RENDER_H
#define IMOABC_RENDER_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/error.h"
#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/path.h"
#include "imoabc/smooth.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define IMOABC_RENDER_MIN_WIDTH_PX 320
#define IMOABC_RENDER_MAX_DIM_PX 8192
/* Default width of the programs' images (a two-column paper figure at 300 dpi
 * is about 2000 px; one column about 1000 px). */
#define IMOABC_RENDER_DEFAULT_WIDTH_PX 1000
/* Algorithms in one front plot, runs groups in one convergence plot. */
#define IMOABC_RENDER_MAX_SERIES 8
/* Longest title or label drawn, in characters: the rest is not drawn (a
 * label, not data). A title wider than the image is drawn at half size, then
 * cut with "..."; legend names are cut at 32 characters. */
#define IMOABC_RENDER_MAX_LABEL 80
/* Largest objective value a front plot takes, in magnitude: no map the
 * library loads comes near it, tick labels of 16 digits still fit, and
 * the axes' spans cannot overflow a double. */
#define IMOABC_RENDER_MAX_VALUE 1e15

/* Fixed colours, 0xRRGGBB. Tests and readers of the images rely on them. */
#define IMOABC_RENDER_RGB_BACKGROUND 0xFFFFFFu /* image background */
#define IMOABC_RENDER_RGB_FREE 0xFFFFFFu       /* free cell, cost 0 */
#define IMOABC_RENDER_RGB_COST_FULL 0xE39A5Cu  /* a free cell of cost 1; cost c
                                                  shades FREE -> COST_FULL by c */
#define IMOABC_RENDER_RGB_BLOCKED 0x3A3A46u    /* blocked cell */
#define IMOABC_RENDER_RGB_ROBOT_CELL 0x9A9AAAu /* blocked only for the robot's size
                                                  (IMOABC_CELL_ROBOT) */
#define IMOABC_RENDER_RGB_START 0xD62728u      /* start disc */
#define IMOABC_RENDER_RGB_GOAL 0x1F77B4u       /* goal diamond */
#define IMOABC_RENDER_RGB_OUTLINE 0x000000u    /* marker and knee outlines */
#define IMOABC_RENDER_RGB_ROBOT 0xD81B60u      /* trajectory and footprints */
/* Paths are coloured along the trade-off with a perceptual ramp (viridis,
 * its first 85 %): the shortest path gets RGB_SHORTEST, the safest
 * RGB_SAFEST, the others evenly spaced by their rank in length. */
#define IMOABC_RENDER_RGB_SHORTEST 0x440154u
#define IMOABC_RENDER_RGB_SAFEST 0x9FDA3Au

/* What a map image shows. Fill it with imoabc_scene_init, then set the
 * parts you have. All pointers stay owned by the caller. */
typedef struct {
    const imoabc_grid_t *grid;   /* required; occupancy/blocked/cost filled */
    int32_t has_start, has_goal;
    imoabc_point_t start, goal;  /* world units */

    /* A Pareto set: paths[0..path_count), any order; each is coloured by its
     * rank in polyline length (shortest to safest). knee is an index into
     * paths or -1; the knee is drawn thick and outlined, and the legend
     * shows paths[knee].obj (length, safety). */
    const imoabc_path_t *paths;
    int32_t path_count;
    int32_t knee;
    /* The curves the robot drives (imoabc/smooth.h), NULL or path_count of
     * them: curves[i] is drawn for paths[i] (its samples, with a small
     * outlined square at each kept corner, where the robot stops to turn)
     * and ranked by its own length; paths[i].obj still gives the legend. */
    const imoabc_curve_t *curves;

    /* A robot trajectory (imoabc_pose_t of kinematics.h: world units, heading
     * in radians from +x): poses[0..pose_count) drawn as a line, with the
     * footprint box (footprint_length along the heading x footprint_width,
     * map units, centre footprint_offset ahead of the pose) drawn at every
     * footprint_every-th pose and at the last; footprint_every 0 picks an
     * interval that shows about 12 boxes. Footprint sizes 0: no boxes. */
    const imoabc_pose_t *poses;
    int32_t pose_count;
    double footprint_length;
    double footprint_width;
    double footprint_offset;
    int32_t footprint_every;

    const char *title;           /* NULL or "" for none */
    const char *units;           /* what a world unit is, for the legend, e.g. "m"
                                    (imoabc_map_unit_name); NULL: "map units" */
} imoabc_scene_t;

/* Where a scene's map lands in the image. */
typedef struct {
    int32_t width_px, height_px;   /* image size */
    double map_x0_px, map_y0_px;   /* image position of the map's top-left corner
                                      (x right, y down, pixel edges at integers) */
    double px_per_unit;            /* image pixels per map unit */
} imoabc_scene_layout_t;

/* One algorithm's front for a front plot. */
typedef struct {
    const char *name;               /* legend label, e.g. "IMO-ABC" */
    const imoabc_objectives_t *pts; /* count points (length, safety) */
    int32_t count;                  /* >= 1 */
    int32_t knee;                   /* index of its knee, -1 for none */
} imoabc_front_series_t;

/* One algorithm's hypervolume histories for a convergence plot:
 * hv[r * iterations + i] is run r's Hv after iteration i (0 = initial). */
typedef struct {
    const char *name;
    const double *hv;
    int32_t runs;       /* >= 1 */
    int32_t iterations; /* entries per run, >= 2 */
} imoabc_hv_series_t;

/* Plot frame: the axes box in the image and the value range it spans. */
typedef struct {
    int32_t width_px, height_px;
    double box_x0_px, box_y0_px, box_x1_px, box_y1_px; /* top-left, bottom-right */
    double x_min, x_max, y_min, y_max;                 /* data at the box edges */
} imoabc_plot_frame_t;

/* ---- drawing here at all ---- */

/* OK when images can be drawn in this process: the renderer loads OSMesa
 * (libOSMesa.so.8, or the library IMOABC_OSMESA_LIBRARY names) at its
 * first image rather than at start, so a program that will draw asks this
 * before its work, not after. Errors: STATE (err names the library and
 * why it did not load). */
imoabc_status_t imoabc_render_available(imoabc_error_t *err);

/* ---- scenes (map, paths, trajectory) ---- */

/* Empty scene over grid: no start, goal, paths or trajectory, knee -1. */
void imoabc_scene_init(imoabc_scene_t *scene, const imoabc_grid_t *grid);

/* Image size and map placement for a scene at width_px. Errors: INVAL. */
imoabc_status_t imoabc_render_scene_layout(const imoabc_scene_t *scene, int32_t width_px,
                                           imoabc_scene_layout_t *layout, imoabc_error_t *err);

/* Render into rgba (len >= 4 * width * height bytes from the layout).
 * Errors: INVAL (a bad scene, rgba NULL), NOMEM (len too small), STATE. */
imoabc_status_t imoabc_render_scene_rgba(const imoabc_scene_t *scene, int32_t width_px,
                                         uint8_t *rgba, size_t len, imoabc_error_t *err);

/* Render and write a PNG. Errors: INVAL, NOMEM, STATE, IO. */
imoabc_status_t imoabc_render_scene_png(const char *png_path, const imoabc_scene_t *scene,
                                        int32_t width_px, imoabc_error_t *err);

/* The call imoabc-plan makes for --png: a map, start, goal and a Pareto set
 * (count may be 0; knee -1 for none); title and units as in the scene. */
imoabc_status_t imoabc_render_plan_png(const char *png_path, const imoabc_grid_t *grid,
                                       imoabc_point_t start, imoabc_point_t goal,
                                       const imoabc_path_t *paths, int32_t count,
                                       int32_t knee, const char *title, const char *units,
                                       int32_t width_px, imoabc_error_t *err);

/* ---- front plots (objective space) ---- */

/* The axes fit the fronts. ideal and nadir may be NULL; when given they are
 * marked (black) where they fall inside the axes, or on the frame in their
 * direction (grey) when outside, and the legend gives their values.
 * Errors: INVAL (no series, an empty series, values that are not finite or
 * beyond IMOABC_RENDER_MAX_VALUE in magnitude), CAPACITY (more than
 * IMOABC_RENDER_MAX_SERIES). */
imoabc_status_t imoabc_render_front_frame(const imoabc_front_series_t *series, int32_t n,
                                          const imoabc_objectives_t *ideal,
                                          const imoabc_objectives_t *nadir, int32_t width_px,
                                          imoabc_plot_frame_t *frame, imoabc_error_t *err);
/* length_units names the unit of the length axis, e.g. "m"
 * (imoabc_map_unit_name); NULL: "map units". rgba holds 4 * width * height
 * bytes of the frame: INVAL when NULL, NOMEM when len is shorter. */
imoabc_status_t imoabc_render_front_rgba(const imoabc_front_series_t *series, int32_t n,
                                         const imoabc_objectives_t *ideal,
                                         const imoabc_objectives_t *nadir, const char *title,
                                         const char *length_units, int32_t width_px,
                                         uint8_t *rgba, size_t len, imoabc_error_t *err);
imoabc_status_t imoabc_render_front_png(const char *png_path,
                                        const imoabc_front_series_t *series, int32_t n,
                                        const imoabc_objectives_t *ideal,
                                        const imoabc_objectives_t *nadir, const char *title,
                                        const char *length_units, int32_t width_px,
                                        imoabc_error_t *err);

/* ---- hypervolume convergence plots ---- */

/* Each series is drawn as its mean over runs with a band of one standard
 * deviation either side (clipped to [0, 1]). Errors as for fronts, plus
 * INVAL for Hv values outside [0, 1]. */
imoabc_status_t imoabc_render_hv_frame(const imoabc_hv_series_t *series, int32_t n,
                                       int32_t width_px, imoabc_plot_frame_t *frame,
                                       imoabc_error_t *err);
imoabc_status_t imoabc_render_hv_rgba(const imoabc_hv_series_t *series, int32_t n,
                                      const char *title, int32_t width_px, uint8_t *rgba,
                                      size_t len, imoabc_error_t *err);
imoabc_status_t imoabc_render_hv_png(const char *png_path, const imoabc_hv_series_t *series,
                                     int32_t n, const char *title, int32_t width_px,
                                     imoabc_error_t *err);

/* ---- time series: panels of lines over a shared x axis ---- */

/* Panels stacked in one image (each 3/4 as tall as the image is wide). */
#define IMOABC_RENDER_MAX_PANELS 4

/* One line: count points (x[i], y[i]), drawn in order. */
typedef struct {
    const char *name;   /* legend label */
    const double *x, *y;
    int32_t count;      /* >= 2 */
} imoabc_line_series_t;

/* One panel: its series and titles; the x range is that of every panel. */
typedef struct {
    const char *title;  /* may be NULL */
    const char *x_title, *y_title;
    const imoabc_line_series_t *series;
    int32_t n_series;   /* 1 .. IMOABC_RENDER_MAX_SERIES */
} imoabc_line_panel_t;

/* Bytes of the RGBA image of n_panels panels width_px wide, 0 for bad
 * arguments. */
size_t imoabc_render_lines_bytes(int32_t n_panels, int32_t width_px);

/* Draw n panels (1 .. IMOABC_RENDER_MAX_PANELS) top to bottom into rgba
 * (len >= imoabc_render_lines_bytes(n, width_px)), or into a PNG. Errors:
 * INVAL (no series, fewer than 2 points, a non-finite value, a bad width
 * or buffer), CAPACITY (too many series), NOMEM, IO. */
imoabc_status_t imoabc_render_lines_rgba(const imoabc_line_panel_t *panels, int32_t n,
                                         int32_t width_px, uint8_t *rgba, size_t len,
                                         imoabc_error_t *err);
imoabc_status_t imoabc_render_lines_png(const char *png_path, const imoabc_line_panel_t *panels,
                                        int32_t n, int32_t width_px, imoabc_error_t *err);

/* ---- the files imoabc-plan and imoabc-bench write ---- */

/* Read a front CSV: header "path,length,safety,knee", then one row per
 * solution with path = 0, 1, 2, ... in order, finite length and safety, knee
 * 0 or 1 (at most one row 1). Writes count rows into objs (capacity cap) and
 * the knee row into *knee (-1 when none). A header-only file gives count 0.
 * Errors: IO, PARSE (file and line in err), CAPACITY (more than cap rows),
 * INVAL. */
imoabc_status_t imoabc_render_read_front_csv(const char *csv_path, imoabc_objectives_t *objs,
                                             int32_t cap, int32_t *count, int32_t *knee,
                                             imoabc_error_t *err);

/* Read a paths CSV: header "path,point,x,y", one row per point in world
 * units; path ids 0, 1, 2, ... and point ids 0, 1, 2, ... within a path, in
 * order; every path has at least 2 points. Paths get obj zeroed (the front
 * CSV carries the objectives). Errors: IO, PARSE, CAPACITY (more than cap
 * paths or more than IMOABC_MAX_PATH_POINTS points in one), INVAL. */
imoabc_status_t imoabc_render_read_paths_csv(const char *csv_path, imoabc_path_t *paths,
                                             int32_t cap, int32_t *count, imoabc_error_t *err);

/* Read a hypervolume CSV: header "run,iteration,hv", rows with run = 0, 1,
 * ... and iteration = 0, 1, ... within a run, hv in [0, 1], every run of the
 * same length. hv (capacity cap values) receives them run after run.
 * Errors: IO, PARSE, CAPACITY, INVAL. */
imoabc_status_t imoabc_render_read_hv_csv(const char *csv_path, double *hv, int32_t cap,
                                          int32_t *runs, int32_t *iterations, imoabc_error_t *err);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_RENDER_H */
