/*
 * imoabc/imoabc.h - umbrella header of libimoabc's core (C99, libm only).
 * Map I/O (mapio.h), rendering (render.h) and collision (collision.h) live
 * outside the core and are included on their own.
 */
#ifndef IMOABC_IMOABC_H
#define IMOABC_IMOABC_H

#include "imoabc/config.h"
#include "imoabc/status.h"
#include "imoabc/rng.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/archive.h"
#include "imoabc/metrics.h"
#include "imoabc/front.h"
#include "imoabc/progress.h"
#include "imoabc/rrt.h"
#include "imoabc/abc.h"
#include "imoabc/nsga2.h"
#include "imoabc/mopso.h"
#include "imoabc/boa.h"
#include "imoabc/anyangle.h"
#include "imoabc/search.h"
#include "imoabc/kinematics.h"
#include "imoabc/tracker.h"
#include "imoabc/smooth.h"

#endif /* IMOABC_IMOABC_H */
