/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness: command-line options and INI config files through the shared option layer. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"

/* The invocation the CLI functions run in: the tool's command names (config sections of the
 * other commands are skipped), running "dsmc". */
static const cli_command tcommands[] = {
    {"dsmc", NULL, ""}, {"md", NULL, ""}, {"hydro", NULL, ""}, {"bifurcation", NULL, ""}};
static cli_ctx tctx = {0, NULL, tcommands, 4, "dsmc", NULL, 0, 0, {0}, 0, 0, 1, NULL, NULL, NULL};

int cli_argc;
char **cli_argv;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static double alpha, lx, xi;
static size_t n_part, grid[2];
static uint64_t seed;
static const char *out_dir, *resume;
static int verbose, wall;
static cli_range range, steps;
static const char *const walls[] = {"sawtooth", "thermal", "periodic", NULL};

static cli_opt opts[] = {
    {"alpha", 'a', CLI_DOUBLE, &alpha, "A", "restitution", CLI_LO_OPEN | CLI_HI_CLOSED, 0, 1, NULL,
     0},
    {"lx", 0, CLI_DOUBLE, &lx, "L", "length", CLI_LO_OPEN, 0, 0, NULL, 0},
    {"xi", 0, CLI_DOUBLE, &xi, "X", "any", 0, 0, 0, NULL, 0},
    {"particles", 'n', CLI_SIZE, &n_part, "N", "count", CLI_LO_CLOSED | CLI_HI_CLOSED, 1, 1e8, NULL,
     0},
    {"seed", 's', CLI_U64, &seed, "S", "seed", 0, 0, 0, NULL, 0},
    {"out", 'o', CLI_STRING, &out_dir, "DIR", "output", 0, 0, 0, NULL, 0},
    {"resume", 0, CLI_STRING, &resume, "DIR", "resume", 0, 0, 0, NULL, 0},
    {"verbose", 'v', CLI_FLAG, &verbose, NULL, "chatty", 0, 0, 0, NULL, 0},
    {"wall", 'w', CLI_CHOICE, &wall, "KIND", "wall", 0, 0, 0, walls, 0},
    {"grid", 'g', CLI_GRID, grid, "MX:MY", "grid", CLI_LO_CLOSED | CLI_HI_CLOSED, 1, 4096, NULL, 0},
    {"delta", 'd', CLI_RANGE, &range, "MIN:MAX:N", "range", CLI_LO_OPEN, 0, 0, NULL, 0},
    {"t", 't', CLI_STEPS, &steps, "MIN:MAX:STEP", "steps", CLI_LO_CLOSED, 0, 0, NULL, 0},
};
enum { N_OPTS = sizeof opts / sizeof opts[0] };

/*
 * Input: argv words separated by spaces or newlines up to the first NUL byte,
 * then INI text. The INI part goes through the config reader (as --config
 * would), then the argv part through cli_parse.
 */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const uint8_t *nul = memchr(data, 0, size);
    size_t argv_len = nul ? (size_t)(nul - data) : 0;
    const char *ini = (const char *)data + (nul ? argv_len + 1 : 0);
    size_t ini_len = size - (nul ? argv_len + 1 : 0);

    for (size_t i = 0; i < N_OPTS; ++i)
        opts[i].seen = 0;
    out_dir = resume = NULL;
    (void)cli_config_string(&tctx, opts, N_OPTS, ini, ini_len, "fuzz.ini");

    if (nul) {
        char *words = malloc(argv_len + 1);
        char **argv = malloc((argv_len / 2 + 3) * sizeof *argv);
        if (words && argv) {
            memcpy(words, data, argv_len);
            words[argv_len] = '\0';
            int argc = 0;
            static char name[] = "dsmc";
            argv[argc++] = name;
            for (char *tok = strtok(words, " \n"); tok; tok = strtok(NULL, " \n"))
                argv[argc++] = tok;
            argv[argc] = NULL;
            (void)cli_parse(&tctx, opts, N_OPTS, argc, argv);
            /* Consume every parsed value so that a dangling pointer shows up under ASan. */
            volatile size_t sink = 0;
            if (out_dir) sink += strlen(out_dir);
            if (resume) sink += strlen(resume);
            if (range.n) sink += (size_t)(cli_range_at(&range, range.n - 1) != 0);
            if (steps.n) sink += (size_t)(cli_range_at(&steps, steps.n - 1) != 0);
            (void)sink;
        }
        free(words);
        free(argv);
    }
    cli_ctx_free(&tctx);
    return 0;
}
