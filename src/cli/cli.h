/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private interface of the vibrogas command-line tool: commands and option tables. */
#ifndef VIBROGAS_CLI_H
#define VIBROGAS_CLI_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "vibrogas/checkpoint.h"
#include "vibrogas/engine.h"
#include "vibrogas/io.h"
#include "vibrogas/run.h"
#include "vibrogas/sample.h"
#include "vibrogas/sweep.h"
#include "vibrogas/walls.h"

/* Exit statuses of every command. */
enum { VG_EXIT_OK = 0, VG_EXIT_RUNTIME = 1, VG_EXIT_USAGE = 2, VG_EXIT_SIGNAL = 130 };

/*
 * One invocation of the tool. main() owns the only one and hands it to the command; the CLI
 * keeps no other mutable state (besides the signal flag, which a handler must reach):
 * the command line (provenance of run.json), the command table (config files skip the
 * sections of the other commands), strings that option values point into (config files,
 * the options of a resumed checkpoint) and the directories cli_prepare_outdir created.
 */
typedef struct cli_ctx cli_ctx;
typedef struct cli_command {
    const char *name;
    int (*run)(cli_ctx *ctx, int argc, char **argv);
    const char *summary;
} cli_command;
struct cli_ctx {
    int argc;
    char **argv;                 /* the whole command line */
    const cli_command *commands; /* the tool's commands */
    size_t n_commands;
    const char *command; /* the running command's name */
    char **store;        /* blocks kept until cli_ctx_free (cli_keep) */
    size_t n_store, cap_store;
    char made[4096];          /* the directory the last cli_prepare_outdir made ... */
    size_t made_top;          /* ... and the length of its prefix that existed before */
    int mpi_rank, mpi_size;   /* under mpirun (VG_MPI): this rank and the ranks; else 0, 1 */
    vg_sweep_monitor monitor; /* the distributed sweep's progress (src/cli/mpi.c) */
    void *monitor_ctx;
    const char *mpi_dir; /* where rank 0 keeps running.txt (the cases in flight) */
};
void cli_ctx_init(cli_ctx *c, int argc, char **argv, const cli_command *commands, size_t n);

/*
 * Distributed sweeps (src/cli/mpi.c; with VG_MPI, else one process). cli_mpi_init starts MPI
 * and sets the rank and size (0 on success); rank 0 runs the command, and cli_mpi_plan makes a
 * sweep plan hand its cases to the other ranks, which run cli_mpi_worker until rank 0's
 * cli_mpi_finish (every rank calls it at the end) tells them to stop.
 */
int cli_mpi_init(cli_ctx *ctx, int *argc, char ***argv);
void cli_mpi_finish(cli_ctx *ctx);
int cli_mpi_worker(cli_ctx *ctx);
void cli_mpi_plan(cli_ctx *ctx, vg_sweep_plan *p);
/* Frees the kept blocks (option strings pointing into them become invalid). */
void cli_ctx_free(cli_ctx *c);

/* One line "vibrogas: error: ..." on stderr. */
void cli_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* One line "vibrogas: warning: ..." on stderr. */
void cli_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Option value types. */
typedef enum cli_opt_type {
    CLI_DOUBLE, /* double *dest */
    CLI_SIZE,   /* size_t *dest (non-negative integer) */
    CLI_U64,    /* uint64_t *dest (seeds) */
    CLI_STRING, /* const char **dest (points into argv or config storage) */
    CLI_CHOICE, /* int *dest: index into choices[] */
    CLI_FLAG,   /* int *dest set to 1 */
    CLI_RANGE,  /* cli_range *dest: "X" or "MIN:MAX:N" (N points, N >= 1) */
    CLI_STEPS,  /* cli_range *dest: "X" or "MIN:MAX:STEP" (step > 0) */
    CLI_GRID    /* size_t dest[2]: "MX:MY" */
} cli_opt_type;

/* Domain of numeric options, checked on the value (and both ends of a range). */
enum {
    CLI_ANY = 0,
    CLI_LO_OPEN = 1,   /* value > lo */
    CLI_LO_CLOSED = 2, /* value >= lo */
    CLI_HI_OPEN = 4,   /* value < hi */
    CLI_HI_CLOSED = 8  /* value <= hi */
};

typedef struct cli_range {
    double min, max; /* equal for a single value */
    double step;     /* CLI_STEPS only */
    size_t n;        /* number of points (1 for a single value) */
} cli_range;

/* The i-th point of a range (i < r->n). */
double cli_range_at(const cli_range *r, size_t i);

typedef struct cli_opt {
    const char *name; /* long option name without "--" (also the INI key) */
    int short_name;   /* single-letter alias, 0 for none */
    cli_opt_type type;
    void *dest;                 /* where the parsed value goes */
    const char *metavar;        /* e.g. "A" or "MIN:MAX:N"; NULL for flags */
    const char *help;           /* one line */
    unsigned bounds;            /* CLI_LO_* | CLI_HI_* */
    double lo, hi;              /* bounds of the domain */
    const char *const *choices; /* CLI_CHOICE: NULL-terminated names */
    int seen;                   /* set to 1 by the parser when the option was given */
} cli_opt;

/* Result of cli_parse. */
enum { CLI_PARSE_OK = 0, CLI_PARSE_HELP = 1, CLI_PARSE_ERROR = 2 };

/*
 * Parses argv (argv[0] is the command name) against @p opts with getopt_long
 * semantics (--name VALUE, --name=VALUE, -x VALUE). "--help"/"-h" is built in.
 * Values are checked against their domain; an error prints one line
 * "vibrogas: error: --alpha must be in (0, 1], got 1.5" and returns
 * CLI_PARSE_ERROR. Positional arguments are rejected.
 */
int cli_parse(cli_ctx *ctx, cli_opt *opts, size_t n_opts, int argc, char **argv);

/* Whether the option called @p name was given (on the command line or in a config file). */
int cli_given(const cli_opt *opts, size_t n_opts, const char *name);

/*
 * Sets one option from its textual value, as cli_parse would (also used by
 * the INI config reader). @p origin names the source in error messages
 * (e.g. "--alpha" or "run.ini:3: alpha"). Returns 0 on success.
 */
int cli_set(cli_opt *opt, const char *value, const char *origin);

/* Finds an option by long name, NULL if absent. */
cli_opt *cli_find(cli_opt *opts, size_t n_opts, const char *name);

/*
 * INI configuration (src/cli/config.c). cli_parse() handles "--config FILE"
 * for every command: the file is applied first, then the command line, so
 * the command line wins. Keys are long option names ('_' may stand for '-'),
 * outside any section or in a [COMMAND] section; sections of other commands
 * are skipped. Flags take true/false, yes/no, on/off or 1/0. Each key may
 * appear once. Errors are one line naming file, line and key:
 *   vibrogas: error: run.ini:3: unknown key 'alpah'
 *   vibrogas: error: run.ini:5: alpha must be in (0, 1], got 1.5
 * String values are copied into storage that lives until exit.
 * Both functions return 0 on success, -1 after printing the error.
 */
int cli_config_file(cli_ctx *ctx, cli_opt *opts, size_t n_opts, const char *path);
/* As cli_config_file on @p len bytes of @p text; @p name stands for the file in messages. */
int cli_config_string(cli_ctx *ctx, cli_opt *opts, size_t n_opts, const char *text, size_t len,
                      const char *name);
/* Keeps a malloc'd block alive until cli_ctx_free() (e.g. strings options point into); frees it
 * and returns -1 if it cannot. */
int cli_keep(cli_ctx *ctx, void *block);

/*
 * Output-directory policy for a fresh run (src/cli/outdir.c): refuses a
 * directory holding a previous run's run.json or an unfinished run's
 * checkpoint.vgck unless @p force (exit status 2, the message names --force
 * and --resume); creates the directory and proves it writable (exit status 1
 * otherwise), so a command fails at start and not after hours of computing.
 * With @p force a stale checkpoint.vgck is removed so that a later --resume
 * cannot continue the previous run into the new results. Call before any
 * work. Returns VG_EXIT_OK or the exit status to return, after printing the
 * one-line error.
 */
int cli_prepare_outdir(cli_ctx *ctx, const char *dir, int force);
/*
 * Removes the directories the last cli_prepare_outdir() created, innermost
 * first, as long as they are empty; main() calls it when a command fails, so
 * that an error found after the directory check (one that needs the resolved
 * engine) leaves no empty directory behind. Results and checkpoints stay.
 */
void cli_outdir_abandon(cli_ctx *ctx);
/* For --resume DIR: the directory must exist and be writable (exit status 1 otherwise). */
int cli_prepare_resume(const char *dir);

/*
 * Signals (src/cli/signals.c). cli_signals_install() makes SIGINT and SIGTERM
 * set cli_signal_flag (to the signal number) and nothing else; a second
 * signal of the same kind kills the process as usual. Long loops check
 * cli_interrupted() between steps, write a checkpoint and return
 * VG_EXIT_SIGNAL (130). The library itself installs no handlers.
 */
extern volatile sig_atomic_t cli_signal_flag;
void cli_signals_install(void);
/* Non-zero once SIGINT or SIGTERM arrived (the signal number). */
int cli_interrupted(void);

/*
 * The start every command shares: parses argv (and --config), prints the help for --help.
 * Returns -1 when the command should go on, else its exit status (0 after the help, 2 after a
 * usage error, whose one line cli_parse printed).
 */
int cli_start(cli_ctx *ctx, cli_opt *opts, size_t n_opts, int argc, char **argv,
              const char *synopsis, const char *about);

/*
 * A command whose option values live in a struct of @p size bytes (allocated and freed here):
 * @p options sets the defaults and returns the table (pointing into the struct) and its
 * length; after cli_start, @p run does the work. Returns the command's exit status.
 */
typedef struct cli_spec {
    size_t size;
    cli_opt *(*options)(void *args, size_t *n_opts);
    int (*run)(cli_ctx *ctx, void *args, int argc, char **argv);
    const char *synopsis, *about;
} cli_spec;
int cli_main(cli_ctx *ctx, const cli_spec *spec, int argc, char **argv);

/* Prints "usage: vibrogas COMMAND SYNOPSIS", @p about, and the option table. */
void cli_help(FILE *fp, const char *command, const char *synopsis, const char *about,
              const cli_opt *opts, size_t n_opts);

/*
 * Checkpoint, resume and interruption for long runs (src/cli/runctl.c).
 *
 * A command puts CLI_RUN_OPTS(&run, "--resume help") in its option table, then:
 *   rc = cli_run_start(&run, "dsmc", opts, n, argc, argv, &out_dir, VG_CKPT_KIND_DSMC,
 *                      may_change, &reader);     (after cli_parse; returns an exit status)
 *   fresh run (reader == NULL): build the engine from the options;
 *   resumed (reader != NULL): the options now hold the checkpoint's values (plus the
 *     command-line overrides named in may_change) and out_dir is the --resume DIR; load the
 *     engine, sampler, series and loop state from reader, then vg_ckpt_reader_free(reader).
 *   run: the driver (run.h) with the hooks of cli_sim_hooks, which write checkpoints with
 *     cli_run_save(&run, out_dir, kind, "dsmc", opts, n, add_records, ctx); on a signal the
 *     command writes what was sampled and returns VG_EXIT_SIGNAL (the checkpoint first).
 * The checkpoint (DIR/checkpoint.vgck) holds the resolved options (record 'ARGV',
 * "--name=value" strings) so --resume needs no other input.
 */

typedef struct cli_run {
    double checkpoint_every; /* simulated time between checkpoints; 0 = only on signals */
    const char *resume;      /* run directory to continue; NULL for a fresh run */
    int force;               /* overwrite a previous run's results */
    int signals;             /* set once cli_signals_install() was called */
} cli_run;

/*
 * Table entries for --force (-f), --checkpoint-every and --resume, in that order;
 * @p resume_help is the help line of --resume (which options may change, say).
 */
/* clang-format off */
#define CLI_RUN_OPTS(r, resume_help)                                                              \
    {"force", 'f', CLI_FLAG, &(r)->force, NULL, "overwrite the results of a previous run in DIR", \
     CLI_ANY, 0, 0, NULL, 0},                                                                     \
    {"checkpoint-every", 0, CLI_DOUBLE, &(r)->checkpoint_every, "T",                              \
     "write DIR/checkpoint.vgck every T of simulated time (default 0: only on SIGINT/SIGTERM)",   \
     CLI_LO_CLOSED, 0, 0, NULL, 0},                                                               \
    {"resume", 0, CLI_STRING, &(r)->resume, "DIR", (resume_help), CLI_ANY, 0, 0, NULL, 0}
/* clang-format on */

/*
 * Resolves a fresh or resumed run after cli_parse(). Fresh: applies the
 * output-directory policy to *out_dir (cli_prepare_outdir). Resumed: opens
 * DIR/checkpoint.vgck (kind @p kind), re-applies its stored options, then the
 * command line again so that options named in @p may_change (NULL-terminated
 * list of long names, may be NULL) win; any other option given with --resume
 * is a usage error. Sets *out_dir to DIR and *reader to the open checkpoint.
 * Installs the signal flag handlers. Returns VG_EXIT_OK or the exit status
 * (2 usage, 1 unreadable/corrupt checkpoint: one line naming the problem, the
 * file left as it was).
 */
int cli_run_start(cli_ctx *ctx, cli_run *run, cli_opt *opts, size_t n_opts, int argc, char **argv,
                  const char **out_dir, uint32_t kind, const char *const *may_change,
                  vg_ckpt_reader **reader);

/*
 * Fault injection for the reliability tests (docs/reliability.md): with the
 * environment variable VIBROGAS_FAULT_AT=T (simulated time, the run's units),
 * returns 1 once, at the first invariant check at or after T; the caller then
 * breaks the engine's state (vg_*_inject_fault) before the check, which must
 * stop the run and keep the last good checkpoint. 0 otherwise.
 */
int cli_fault_due(double t);

/*
 * Domain check for sizes that must fit memory: fails with exit status 2 and
 * "vibrogas: error: --particles 1e+10 needs 1.3e+03 GiB, more than this
 * machine's 125 GiB of memory" when @p bytes exceeds the physical memory.
 * @p what names the option ("--particles"), @p value its value.
 */
int cli_check_memory(const char *what, double value, double bytes);

/* Writes the checkpoint's records: called by cli_run_save with the open writer. */
typedef vg_status (*cli_ckpt_fill)(vg_ckpt_writer *w, void *ctx);

/*
 * Writes DIR/checkpoint.vgck atomically: the resolved options (record 'ARGV')
 * and whatever @p fill adds. The previous checkpoint stays intact if anything
 * fails. Returns VG_EXIT_OK or VG_EXIT_RUNTIME after a one-line error.
 */
int cli_run_save(const cli_run *run, const char *dir, uint32_t kind, const char *command,
                 const cli_opt *opts, size_t n_opts, cli_ckpt_fill fill, void *ctx);

/*
 * The given options as "--name=value" strings that cli_parse() turns back
 * into the same values (numbers with %.17g), leaving out --resume, --force
 * and --config. One malloc'd block (free it); *n strings.
 */
char **cli_opts_dump(const cli_opt *opts, size_t n_opts, size_t *n);

/*
 * What the two simulation commands (dsmc, md) share besides run control (src/cli/runout.c).
 */

/* Monotonic wall-clock seconds, for progress lines only. */
double cli_wall_clock(void);

/* Names of --wall (index 3, "vibrating", is the sawtooth wall) and the wall kind of an index. */
extern const char *const cli_wall_names[];
vg_wall_kind cli_wall_kind(int choice);

/* The velocity unit of a run's code units: "v_b", "sqrt(T_w/m)" or "initial sqrt(T/m)". */
const char *cli_velocity_unit(vg_wall_kind kind);

/*
 * The run driver (run.h) behind `vibrogas dsmc` and `vibrogas md`: checkpoints written to
 * OUT/checkpoint.vgck with the options (cli_run_save), the stop request of SIGINT/SIGTERM, the
 * fault injection of the reliability tests, and a progress line on a terminal.
 */

typedef struct cli_sim {
    const char *command; /* "dsmc", "md" */
    cli_run *run;
    const char *out;
    cli_opt *opts;
    size_t n_opts;
    int show;                  /* progress line on stderr */
    double t0_wall, last_show; /* set by cli_sim_hooks */
    int reported;              /* an error was printed already */
} cli_sim;

/* A fresh engine of @p type from @p cfg, or the one of the checkpoint @p ck; VG_EXIT_OK or an
 * exit status after a one-line error ("cannot resume: ..." for a checkpoint). */
int cli_sim_engine(const vg_engine_type *type, const void *cfg, vg_ckpt_reader *ck, int threads,
                   vg_engine **out);
/* The hooks of @p s into @p h. */
vg_status cli_sim_hooks(cli_sim *s, vg_run_hooks *h);
/* The run of @p eng with the hooks of @p s (and @p frame, may be NULL), resumed from @p ck when
 * given (freed here): VG_EXIT_OK and the run in *out, or an exit status after a one-line
 * error. */
int cli_sim_start(cli_sim *s, vg_engine *eng, vg_run_config *rc, vg_ckpt_reader *ck,
                  vg_status (*frame)(void *, vg_run *, uint64_t), vg_run **out);
/* vg_run_execute, then the end of the progress line: VG_EXIT_OK (also when stopped by a
 * signal: vg_run_summary_get().stopped says so), or VG_EXIT_RUNTIME after a one-line error. */
int cli_sim_execute(cli_sim *s, vg_run *r);

/*
 * A density and temperature field read from a fields.csv (x,y,n,T,... in the engines' layout:
 * rows with x fastest; empty bins may have an empty or NaN T): mx x my bins, arrays malloc'd.
 * cli_read_fields returns VG_EXIT_OK, or VG_EXIT_USAGE after a one-line error naming the
 * file and line.
 */
typedef struct cli_field {
    double *n, *T;
    double *Tx, *Ty; /* NaN where the file has no Tx, Ty columns or the bin is empty */
    size_t mx, my;
    double x_first; /* x of the first row (the first bin's centre) */
} cli_field;
int cli_read_fields(const char *path, cli_field *f);
void cli_field_free(cli_field *f);

/*
 * The final particles of a dsmc or md run directory (DIR/final.vgck, written at the end of every
 * run): n particles, xyv = x[n], y[n], vx[n], vy[n] (malloc'd) in the run's box lx x ly of its
 * own length unit. cli_read_state returns VG_EXIT_OK, or VG_EXIT_USAGE after a one-line error.
 */
typedef struct cli_state {
    double *xyv;
    size_t n;
    double lx, ly;
    double margin; /* closest approach of a centre to a wall in that run (0, or sigma/2) */
} cli_state;
int cli_read_state(const char *dir, cli_state *s);
void cli_state_free(cli_state *s);
/*
 * The energy results of a run into run.json: kinetic energy at the start and end, the wall's
 * and the collisions' totals and their balance residual, the window's mean wall power and
 * dissipation, and (walls only) the mean wall force times @p force_scale (1/(L_y n_bar) gives
 * wall_pressure_over_nbar).
 */
void cli_json_run_energy(vg_json *j, const vg_run *r, double force_scale);
/* Writes DIR/final.vgck: the engine's records (the state --init-from reads). */
int cli_write_final(const char *dir, const vg_engine *e);

/*
 * The order parameter of a run's time-averaged fields into run.json's results: "f1" (|f_1| of
 * the strip [3L_x/4, L_x] of fields.csv, docs/reproduction.md); nothing without a snapshot.
 */
void cli_json_order(vg_json *j, const vg_sample *smp);

/* Writes run.json at @p path (atomically), or returns an exit status after a one-line error. */
typedef int (*cli_json_fn)(const char *path, void *ctx);

/*
 * Writes a run's results into @p dir: fields.csv (positions scaled by @p x_scale) if the
 * sampler took a snapshot (a warning otherwise), timeseries.csv, then run.json through
 * @p json. Stops at the first failure. Returns VG_EXIT_OK or VG_EXIT_RUNTIME after a
 * one-line error.
 */
int cli_write_results(const char *dir, const vg_sample *smp, double x_scale, const vg_series *ser,
                      cli_json_fn json, void *ctx);

/*
 * Writes a table through @p fn to @p path atomically (vg_afile: complete or absent), or to
 * stdout for "-". Returns fn's exit status, or VG_EXIT_RUNTIME after a one-line error when the
 * file cannot be opened or committed (or stdout flushed); a failing fn leaves no file.
 */
int cli_emit(const char *path, int (*fn)(FILE *fp, const void *ctx), const void *ctx);

/* Commands: each returns an exit status. argv[0] is the command name. */
int cmd_transport(cli_ctx *ctx, int argc, char **argv);
int cmd_refstate(cli_ctx *ctx, int argc, char **argv);
int cmd_marginal(cli_ctx *ctx, int argc, char **argv);
int cmd_spectrum(cli_ctx *ctx, int argc, char **argv);
int cmd_hydro(cli_ctx *ctx, int argc, char **argv);
int cmd_bifurcation(cli_ctx *ctx, int argc, char **argv);
int cmd_dsmc(cli_ctx *ctx, int argc, char **argv);
int cmd_md(cli_ctx *ctx, int argc, char **argv);
int cmd_sweep(cli_ctx *ctx, int argc, char **argv);
int cmd_paper(cli_ctx *ctx, int argc, char **argv);
int cmd_atlas(cli_ctx *ctx, int argc, char **argv);
int cmd_effective(cli_ctx *ctx, int argc, char **argv);

#endif
