/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Runtime version, git hash and threading information. */
#include "vibrogas/version.h"
#include "vibrogas/core.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#ifndef VG_GITHASH
#define VG_GITHASH "unknown"
#endif

const char *vg_version(void)
{
    return VG_VERSION_STRING;
}

const char *vg_githash(void)
{
    return VG_GITHASH;
}

int vg_max_threads(void)
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}
