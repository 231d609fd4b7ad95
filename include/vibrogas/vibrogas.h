/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file vibrogas.h
 * Umbrella header of libvibrogas.
 *
 * Unit systems (stated once, here):
 *  - Theory (transport, refstate, stability): dimensionless; lengths xi in the
 *    scaled hydrodynamic coordinate of the paper (Eqs. 2.15, 3.3).
 *  - DSMC: lambda_bar = 1 (mean free path at the mean density), m = 1,
 *    velocities in units of v_b (sawtooth wall), sqrt(T_w/m) (thermal wall) or
 *    the initial sqrt(T/m) (periodic box); time in lambda_bar / velocity unit.
 *  - MD: sigma = 1, m = 1, same velocity units; time in sigma / velocity unit.
 *  - Temperature T = m <|v-u|^2> / 2 in 2D (k_B = 1).
 */
#ifndef VIBROGAS_H
#define VIBROGAS_H

#include "vibrogas/checkpoint.h"
#include "vibrogas/core.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/edmd.h"
#include "vibrogas/effective.h"
#include "vibrogas/engine.h"
#include "vibrogas/hydro.h"
#include "vibrogas/io.h"
#include "vibrogas/linear.h"
#include "vibrogas/order.h"
#include "vibrogas/refstate.h"
#include "vibrogas/repro.h"
#include "vibrogas/rng.h"
#include "vibrogas/run.h"
#include "vibrogas/sample.h"
#include "vibrogas/stability.h"
#include "vibrogas/sweep.h"
#include "vibrogas/transport.h"
#include "vibrogas/version.h"
#include "vibrogas/walls.h"

#endif
