/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Option layer: INI config files (--config), command line precedence, output-directory policy;
 * the run commands' shared pieces (series rows, loop records in checkpoints, results). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli/cli.h"
#include "vg_test.h"
#include "vibrogas/checkpoint.h"
#include "vibrogas/io.h"

/* The invocation the CLI functions run in: the tool's command names (config sections of the
 * other commands are skipped), running "dsmc". */
static const cli_command tcommands[] = {
    {"dsmc", NULL, ""}, {"md", NULL, ""}, {"hydro", NULL, ""}, {"bifurcation", NULL, ""}};
static cli_ctx tctx = {0, NULL, tcommands, 4, "dsmc", NULL, 0, 0, {0}, 0, 0, 1, NULL, NULL, NULL};

/* The tool's globals live in main.c, which this test does not link. */
int cli_argc;
char **cli_argv;

static double alpha;
static size_t n_part;
static const char *out_dir;
static int verbose, wall;
static size_t grid[2];
static double checkpoint_every;
static const char *const walls[] = {"sawtooth", "thermal", "periodic", NULL};

static cli_opt opts[] = {
    {"alpha", 'a', CLI_DOUBLE, &alpha, "A", "restitution", CLI_LO_OPEN | CLI_HI_CLOSED, 0, 1, NULL,
     0},
    {"particles", 'n', CLI_SIZE, &n_part, "N", "particles", CLI_LO_CLOSED, 1, 0, NULL, 0},
    {"out", 'o', CLI_STRING, &out_dir, "DIR", "output", 0, 0, 0, NULL, 0},
    {"verbose", 'v', CLI_FLAG, &verbose, NULL, "chatty", 0, 0, 0, NULL, 0},
    {"wall", 0, CLI_CHOICE, &wall, "KIND", "wall", 0, 0, 0, walls, 0},
    {"grid", 0, CLI_GRID, grid, "MX:MY", "grid", CLI_LO_CLOSED, 1, 0, NULL, 0},
    {"checkpoint-every", 0, CLI_DOUBLE, &checkpoint_every, "T", "interval", CLI_LO_CLOSED, 0, 0,
     NULL, 0},
};
enum { N_OPTS = sizeof opts / sizeof opts[0] };

static void reset(void)
{
    alpha = 0.9;
    n_part = 100;
    out_dir = "out";
    verbose = 0;
    wall = 0;
    grid[0] = grid[1] = 1;
    checkpoint_every = 0;
    for (size_t i = 0; i < N_OPTS; ++i)
        opts[i].seen = 0;
}

/* A run.json writer for cli_write_results: an empty object. */
static int json_stub(const char *path, void *ctx)
{
    (void)ctx;
    FILE *fp = fopen(path, "w");
    if (!fp) return VG_EXIT_RUNTIME;
    fputs("{}\n", fp);
    return fclose(fp) == 0 ? VG_EXIT_OK : VG_EXIT_RUNTIME;
}

static char errbuf[4096];
static char errpath[4096];

/* Sends stderr to errpath until capture_end(); returns the saved descriptor. */
static int capture_begin(FILE **cap)
{
    fflush(stderr);
    int saved = dup(STDERR_FILENO);
    *cap = fopen(errpath, "w+");
    dup2(fileno(*cap), STDERR_FILENO);
    return saved;
}

/* Restores stderr and puts what was written to it into errbuf. */
static void capture_end(FILE *cap, int saved)
{
    fflush(stderr);
    dup2(saved, STDERR_FILENO);
    close(saved);
    rewind(cap);
    size_t k = fread(errbuf, 1, sizeof errbuf - 1, cap);
    errbuf[k] = '\0';
    fclose(cap);
}

/*
 * Runs cli_parse on a space-separated command line with stderr captured in
 * errbuf (without its trailing newline).
 */
static int parse(const char *line)
{
    /* Static: string options point into argv, which must outlive parsing. */
    static char buf[2048];
    snprintf(buf, sizeof buf, "%s", line);
    char *argv[64];
    int argc = 0;
    static char name[] = "dsmc";
    argv[argc++] = name;
    for (char *tok = strtok(buf, " "); tok && argc < 63; tok = strtok(NULL, " "))
        argv[argc++] = tok;
    argv[argc] = NULL;
    reset();
    FILE *cap = NULL;
    int saved = capture_begin(&cap);
    int rc = cli_parse(&tctx, opts, N_OPTS, argc, argv);
    capture_end(cap, saved);
    /* One line at most. */
    char *nl = strchr(errbuf, '\n');
    int lines = 0;
    for (char *p = errbuf; *p; ++p)
        lines += *p == '\n';
    if (nl && nl[1] == '\0') *nl = '\0';
    if (lines > 1) printf("more than one error line: %s\n", errbuf);
    return rc;
}

static void write_file(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    if (fp) {
        fputs(text, fp);
        fclose(fp);
    }
}

int main(void)
{
    gsl_set_error_handler_off();
    const char *tmp = vg_test_tmpdir("config");
    vg_test(tmp != NULL, "temporary directory");
    if (!tmp) return vg_test_summary("test_config");
    char dir[4096], ini[4096];
    snprintf(dir, sizeof dir, "%s", tmp);
    vg_io_join(errpath, sizeof errpath, dir, "stderr.txt");
    vg_io_join(ini, sizeof ini, dir, "run.ini");
    if (chdir(dir) != 0) return vg_test_summary("test_config");

    /* Command line only: domain errors keep their documented form. */
    vg_test_int(parse("--alpha 1.5"), CLI_PARSE_ERROR, "alpha 1.5 rejected");
    vg_test(!strcmp(errbuf, "vibrogas: error: --alpha must be in (0, 1], got 1.5"),
            "argv domain message: %s", errbuf);
    vg_test_int(parse("--alpha 0.83 -n 2500 --out runs/a --wall thermal"), CLI_PARSE_OK,
                "argv accepted");
    vg_test(alpha == 0.83 && n_part == 2500 && !strcmp(out_dir, "runs/a") && wall == 1,
            "argv values applied");

    /* Grouped short flags: more options than argv words (overflowed a buffer once; the
     * config fuzzer found it). */
    vg_test_int(parse("-vvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvv -vv -n 5"), CLI_PARSE_OK,
                "grouped flags");
    vg_test(verbose == 1 && n_part == 5, "grouped flags applied");

    /* A full config: top-level keys, own section, another command's section, comments. */
    write_file("run.ini", "; sweep setup\n"
                          "alpha = 0.7\n"
                          "\n"
                          "[md]\n"
                          "alpha = 0.2   ; not ours\n"
                          "[bifurcation]\n"
                          "xi = 1.5      ; nor this\n"
                          "[dsmc]\n"
                          "particles = 4000\n"
                          "out = results/run 1\n"
                          "verbose = yes\n"
                          "wall = periodic\n"
                          "grid = 8:4\n"
                          "checkpoint_every = 2.5\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_OK, "config file accepted: %s", errbuf);
    vg_test(alpha == 0.7, "top-level key applied (alpha = %g)", alpha);
    vg_test(n_part == 4000 && verbose == 1 && wall == 2 && grid[0] == 8 && grid[1] == 4,
            "section keys applied, [md] and [bifurcation] sections skipped");
    vg_test(out_dir && !strcmp(out_dir, "results/run 1"), "string value kept after parsing");
    vg_test(checkpoint_every == 2.5, "underscore stands for '-' in keys");
    vg_test(opts[0].seen && opts[1].seen, "options from the file count as given");

    /* The command line wins, wherever --config appears in it. */
    vg_test_int(parse("--alpha 0.83 --config run.ini"), CLI_PARSE_OK, "argv + config");
    vg_test(alpha == 0.83 && n_part == 4000, "command line wins (before --config)");
    vg_test_int(parse("--config=run.ini -a 0.61 --out x"), CLI_PARSE_OK, "config + argv");
    vg_test(alpha == 0.61 && !strcmp(out_dir, "x"), "command line wins (after --config)");

    /* Errors name file, line and key. */
    write_file("run.ini", "[dsmc]\nparticles = 10\nalpah = 0.5\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_ERROR, "unknown key rejected");
    vg_test(!strcmp(errbuf, "vibrogas: error: run.ini:3: unknown key 'alpah'"),
            "unknown key message: %s", errbuf);
    write_file("run.ini", "# comment\n\n[dsmc]\nparticles = 10\nalpha = 1.5\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_ERROR, "bad value rejected");
    vg_test(!strcmp(errbuf, "vibrogas: error: run.ini:5: alpha must be in (0, 1], got 1.5"),
            "bad value message: %s", errbuf);
    vg_test_int(parse("--alpha 0.5 --config run.ini"), CLI_PARSE_ERROR,
                "a bad file value is an error even when argv overrides it");
    write_file("run.ini", "particles = lots\n");
    parse("--config run.ini");
    vg_test(!strcmp(errbuf, "vibrogas: error: run.ini:1: particles expects a non-negative "
                            "integer, got 'lots'"),
            "type error message: %s", errbuf);
    write_file("run.ini", "alpha = 0.5\nthis line has no equals sign\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_ERROR, "syntax error rejected");
    vg_test(strstr(errbuf, "run.ini:2: syntax error") != NULL, "syntax error message: %s", errbuf);
    write_file("run.ini", "alpha = 0.5\n[dsmc]\nalpha = 0.6\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_ERROR, "duplicate key rejected");
    vg_test(strstr(errbuf, "run.ini:3: key 'alpha' set twice (first on line 1)") != NULL,
            "duplicate key message: %s", errbuf);
    write_file("run.ini", "[dsmcc]\nalpha = 0.6\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_ERROR, "unknown section rejected");
    vg_test(strstr(errbuf, "run.ini:1: unknown section [dsmcc]") != NULL,
            "unknown section message: %s", errbuf);
    write_file("run.ini", "verbose = maybe\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_ERROR, "bad flag value rejected");
    vg_test(strstr(errbuf, "run.ini:1: verbose must be true or false, got 'maybe'") != NULL,
            "flag message: %s", errbuf);
    write_file("run.ini", "verbose = off\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_OK, "flag off accepted");
    vg_test(verbose == 0, "flag off");
    write_file("run.ini", "config = other.ini\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_ERROR, "nested config rejected");
    vg_test(strstr(errbuf, "run.ini:1: unknown key 'config'") != NULL, "nested message: %s",
            errbuf);
    write_file("run.ini", "out =\n");
    vg_test_int(parse("--config run.ini"), CLI_PARSE_ERROR, "empty string value rejected");
    vg_test(strstr(errbuf, "run.ini:1: out needs a non-empty value") != NULL,
            "empty value message: %s", errbuf);
    {
        char longline[400];
        memset(longline, 'x', sizeof longline);
        memcpy(longline, "out = ", 6);
        longline[sizeof longline - 2] = '\n';
        longline[sizeof longline - 1] = '\0';
        char text[512];
        snprintf(text, sizeof text, "alpha = 0.5\n%s", longline);
        write_file("run.ini", text);
        vg_test_int(parse("--config run.ini"), CLI_PARSE_ERROR, "over-long line rejected");
        vg_test(strstr(errbuf, "run.ini:2: line too long") != NULL, "long line message: %s",
                errbuf);
    }
    vg_test_int(parse("--config missing.ini"), CLI_PARSE_ERROR, "missing file rejected");
    vg_test(strstr(errbuf, "cannot read config file 'missing.ini'") != NULL,
            "missing file message: %s", errbuf);
    write_file("run.ini", "alpha = 0.5\n");
    vg_test_int(parse("--config run.ini --config run.ini"), CLI_PARSE_ERROR, "two --config");
    vg_test_int(parse("--config run.ini --help"), CLI_PARSE_HELP, "--help still wins");

    /* Through the tool itself: a real command reads the same file. */
    {
        char cmd[8192], out[4096];
        write_file("t.ini", "[transport]\nalpha = 1.5\n");
        snprintf(cmd, sizeof cmd, "'%s' transport --config t.ini 2>&1", VG_CLI);
        vg_test_int(vg_test_run(cmd, out, sizeof out), 2, "CLI: bad config value exits 2");
        vg_test(!strcmp(out, "vibrogas: error: t.ini:2: alpha must be in (0, 1], got 1.5\n"),
                "CLI: one-line error naming file, line and key: %s", out);
        write_file("t.ini", "alpha = 0.8\n");
        snprintf(cmd, sizeof cmd, "'%s' transport --config t.ini --alpha 0.7 2>&1", VG_CLI);
        vg_test_int(vg_test_run(cmd, out, sizeof out), 0, "CLI: config + override exits 0");
        vg_test(strstr(out, "\n0.69999999999999996,") != NULL, "CLI: command line wins: %s", out);
        snprintf(cmd, sizeof cmd, "'%s' transport --config nope.ini 2>&1", VG_CLI);
        vg_test_int(vg_test_run(cmd, out, sizeof out), 2, "CLI: missing config file exits 2");
    }

    /* Output-directory policy through an engine command: at start, before any work. */
    {
        char cmd[8192], out[4096];
        const char *run = "dsmc --alpha 0.9 --lx 4 --ly 2 --ppc 5 --time 2 --seed 3 -q";
        write_file("notadir", "x\n");
        snprintf(cmd, sizeof cmd, "'%s' %s -o notadir/run 2>&1", VG_CLI, run);
        vg_test_int(vg_test_run(cmd, out, sizeof out), 1,
                    "CLI: unwritable output directory exits 1");
        vg_test(strstr(out, "vibrogas: error: cannot create directory 'notadir/run'") != NULL,
                "CLI: clear message at start: %s", out);
        snprintf(cmd, sizeof cmd, "'%s' %s -o clirun 2>&1", VG_CLI, run);
        vg_test_int(vg_test_run(cmd, out, sizeof out), 0, "CLI: first run exits 0");
        vg_test_int(vg_test_run(cmd, out, sizeof out), 2, "CLI: second run into it exits 2");
        vg_test(strstr(out, "holds the results of a previous run") && strstr(out, "--force"),
                "CLI: refusal names --force: %s", out);
        snprintf(cmd, sizeof cmd, "'%s' %s -o clirun --force 2>&1", VG_CLI, run);
        vg_test_int(vg_test_run(cmd, out, sizeof out), 0, "CLI: --force overwrites");
    }

    /* The same reader on a string (the fuzzing entry point). */
    reset();
    const char text[] = "[dsmc]\nalpha=0.25\n";
    vg_test_int(cli_config_string(&tctx, opts, N_OPTS, text, sizeof text - 1, "mem.ini"), 0,
                "string config");
    vg_test(alpha == 0.25, "string config applied");

    /* Output directories. */
    vg_test_int(cli_prepare_outdir(&tctx, "fresh/run", 0), VG_EXIT_OK, "fresh directory accepted");
    vg_test(vg_io_exists("fresh/run"), "directory created at start");
    write_file("fresh/run/run.json", "{}\n");
    write_file("fresh/run/checkpoint.vgck", "x");
    fflush(stderr);
    vg_test_int(cli_prepare_outdir(&tctx, "fresh/run", 0), VG_EXIT_USAGE,
                "previous results refused without --force");
    vg_test_int(cli_prepare_outdir(&tctx, "fresh/run", 1), VG_EXIT_OK, "--force accepted");
    vg_test(vg_io_exists("fresh/run/run.json") && !vg_io_exists("fresh/run/checkpoint.vgck"),
            "--force removes only the stale checkpoint");
    vg_io_mkdir_p("fresh/run2");
    write_file("fresh/run2/checkpoint.vgck", "x");
    vg_test_int(cli_prepare_outdir(&tctx, "fresh/run2", 0), VG_EXIT_USAGE,
                "unfinished run's checkpoint refused without --force");
    write_file("plainfile", "not a directory\n");
    /* Works as root too: no permission bits involved. */
    vg_test_int(cli_prepare_outdir(&tctx, "plainfile/sub", 0), VG_EXIT_RUNTIME,
                "unwritable directory is an error at start");
    vg_test_int(cli_prepare_resume("fresh/run"), VG_EXIT_OK, "resume directory accepted");
    vg_test_int(cli_prepare_resume("nowhere"), VG_EXIT_RUNTIME, "missing resume directory");

    /* Resolved options round-trip through their text form, bit for bit. */
    {
        parse("--alpha 0.1 --particles 7 --out a/b --grid 3:5 -v --wall thermal");
        alpha = 0.1 + 0.2; /* a value whose shortest text is not its %g form */
        size_t nd = 0;
        char **dump = cli_opts_dump(opts, N_OPTS, &nd);
        vg_test(dump != NULL && nd == 6, "dump of the given options (%zu)", nd);
        double a0 = alpha;
        char *argv[16];
        static char name[] = "dsmc";
        argv[0] = name;
        for (size_t i = 0; dump && i < nd && i < 14; ++i)
            argv[i + 1] = dump[i];
        reset();
        vg_test_int(cli_parse(&tctx, opts, N_OPTS, (int)nd + 1, argv), CLI_PARSE_OK,
                    "dump parses back");
        vg_test(memcmp(&alpha, &a0, sizeof a0) == 0 && n_part == 7 && !strcmp(out_dir, "a/b") &&
                    grid[0] == 3 && grid[1] == 5 && verbose == 1 && wall == 1,
                "every value restored exactly");
        free(dump);
    }

    /* Checkpoint + resume through the run-control helper (no engine: one record of state). */
    {
        static cli_run run;
        static const char *outd;
        static cli_opt ropts[] = {
            {"alpha", 0, CLI_DOUBLE, &alpha, "A", "", CLI_LO_OPEN | CLI_HI_CLOSED, 0, 1, NULL, 0},
            {"t-end", 0, CLI_DOUBLE, &checkpoint_every, "T", "", CLI_LO_OPEN, 0, 0, NULL, 0},
            {"out", 0, CLI_STRING, &outd, "DIR", "", 0, 0, 0, NULL, 0},
            CLI_RUN_OPTS(&run, "continue the run in DIR"),
        };
        const size_t nr = sizeof ropts / sizeof ropts[0];
        const char *const may_change[] = {"t-end", NULL};
        static char a0[] = "dsmc", a1[] = "--alpha=0.37", a2[] = "--out=rc", a3[] = "--t-end=4";
        static char a4[] = "--checkpoint-every=0.5";
        char *av[] = {a0, a1, a2, a3, a4, NULL};
        vg_ckpt_reader *rd = NULL;
        vg_test_int(cli_parse(&tctx, ropts, nr, 5, av), CLI_PARSE_OK, "run options parse");
        vg_test_int(cli_run_start(&tctx, &run, ropts, nr, 5, av, &outd,
                                  VG_CKPT_TAG('T', 'E', 'S', 'T'), may_change, &rd),
                    VG_EXIT_OK, "fresh run starts");
        vg_test(rd == NULL && vg_io_exists("rc"), "fresh: no reader, directory made");
        vg_test_int(cli_run_save(&run, outd, VG_CKPT_TAG('T', 'E', 'S', 'T'), "dsmc", ropts, nr,
                                 NULL, NULL),
                    VG_EXIT_OK, "checkpoint written");
        /* Resume with a longer t-end: alpha and out come from the checkpoint. */
        memset(&run, 0, sizeof run);
        alpha = 0.9;
        outd = NULL;
        for (size_t i = 0; i < nr; ++i)
            ropts[i].seen = 0;
        static char b1[] = "--resume=rc", b2[] = "--t-end=8", b3[] = "--alpha=0.5";
        char *bv[] = {a0, b1, b2, NULL};
        cli_parse(&tctx, ropts, nr, 3, bv);
        vg_test_int(cli_run_start(&tctx, &run, ropts, nr, 3, bv, &outd,
                                  VG_CKPT_TAG('T', 'E', 'S', 'T'), may_change, &rd),
                    VG_EXIT_OK, "resume starts");
        vg_test(rd != NULL && alpha == 0.37 && checkpoint_every == 8.0 && outd &&
                    !strcmp(outd, "rc"),
                "resumed: stored options back, allowed override wins, out = the run directory");
        vg_ckpt_reader_free(rd);
        rd = NULL;
        char *cv[] = {a0, b1, b3, NULL};
        memset(&run, 0, sizeof run);
        for (size_t i = 0; i < nr; ++i)
            ropts[i].seen = 0;
        cli_parse(&tctx, ropts, nr, 3, cv);
        vg_test_int(cli_run_start(&tctx, &run, ropts, nr, 3, cv, &outd,
                                  VG_CKPT_TAG('T', 'E', 'S', 'T'), may_change, &rd),
                    VG_EXIT_USAGE, "changing alpha on resume is a usage error");
        /* A corrupted checkpoint: exit 1, file left as it was. */
        FILE *fp = fopen("rc/checkpoint.vgck", "r+b");
        if (fp) {
            fseek(fp, 70, SEEK_SET);
            fputc('#', fp);
            fclose(fp);
        }
        fp = fopen("rc/checkpoint.vgck", "rb");
        char before[4096], after[4096];
        size_t nb = fp ? fread(before, 1, sizeof before, fp) : 0;
        if (fp) fclose(fp);
        memset(&run, 0, sizeof run);
        for (size_t i = 0; i < nr; ++i)
            ropts[i].seen = 0;
        cli_parse(&tctx, ropts, nr, 2, bv);
        vg_test_int(cli_run_start(&tctx, &run, ropts, nr, 2, bv, &outd,
                                  VG_CKPT_TAG('T', 'E', 'S', 'T'), may_change, &rd),
                    VG_EXIT_RUNTIME, "corrupted checkpoint: exit status 1");
        fp = fopen("rc/checkpoint.vgck", "rb");
        size_t na = fp ? fread(after, 1, sizeof after, fp) : 0;
        if (fp) fclose(fp);
        vg_test(rd == NULL && nb > 64 && na == nb && !memcmp(before, after, nb),
                "corrupted checkpoint left as it was");
    }

    /* What the run commands share (runout.c): series rows, loop records, results. */
    {
        vg_series *ser = NULL, *ser2 = NULL;
        vg_sample *smp = NULL, *smp2 = NULL;
        const vg_sample_config sc = {2, 1, 2.0, 1.0, 1.0, 0.0};
        vg_test(vg_series_new(&ser) == VG_OK && vg_series_new(&ser2) == VG_OK &&
                    vg_sample_new(&sc, &smp) == VG_OK && vg_sample_new(&sc, &smp2) == VG_OK,
                "series and samplers made");
        /* The run driver's series rows and loop records are tested in test_run. */
        const vg_series_row r0 = {2.0, 10.0, 3.0, 2.0, 7}, r1 = {5.0, 12.0, 4.0, 4.0, 9};
        vg_test(vg_series_append(ser, &r0) == VG_OK && vg_series_append(ser, &r1) == VG_OK,
                "series rows");
        const double x[3] = {0.25, 1.5, 1.75}, y[3] = {0.5, 0.5, 0.25};
        const double vx[3] = {1.0, -2.0, 0.5}, vy[3] = {0.0, 3.0, -1.0};
        vg_sample_add(smp, 3, x, y, vx, vy);
        /* Results: fields.csv, timeseries.csv, then run.json through the callback. */
        vg_test(cli_prepare_outdir(&tctx, "res", 0) == VG_EXIT_OK, "results directory");
        vg_test_int(cli_write_results("res", smp, 1.0, ser, json_stub, NULL), VG_EXIT_OK,
                    "results written");
        vg_test(vg_io_exists("res/fields.csv") && vg_io_exists("res/timeseries.csv") &&
                    vg_io_exists("res/run.json"),
                "fields.csv, timeseries.csv and run.json in the directory");
        vg_test_int(cli_write_results("no/such/dir", smp, 1.0, ser, json_stub, NULL),
                    VG_EXIT_RUNTIME, "an unwritable directory: exit status 1");
        vg_test(!vg_io_exists("no"), "nothing made for an unwritable directory");
        /* A run that ended in the transient: no snapshot, so no fields.csv (and a warning). */
        vg_sample_reset(smp);
        vg_test(cli_prepare_outdir(&tctx, "res0", 0) == VG_EXIT_OK, "second results directory");
        vg_test_int(cli_write_results("res0", smp, 1.0, ser, json_stub, NULL), VG_EXIT_OK,
                    "results without a snapshot written");
        vg_test(!vg_io_exists("res0/fields.csv") && vg_io_exists("res0/timeseries.csv") &&
                    vg_io_exists("res0/run.json"),
                "no snapshot: timeseries.csv and run.json, no fields.csv");
        vg_series_free(ser);
        vg_series_free(ser2);
        vg_sample_free(smp);
        vg_sample_free(smp2);
    }

    /* Sizes that cannot fit memory are refused before any allocation. */
    vg_test_int(cli_check_memory("--particles", 1e6, 1e6 * 100.0), VG_EXIT_OK, "1e6 particles fit");
    vg_test_int(cli_check_memory("--particles", 1e15, 1e15 * 100.0), VG_EXIT_USAGE,
                "1e15 particles (1e17 bytes) refused");

    /* Signals only set the flag; a second one kills as usual (in a child process). */
    pid_t pid = fork();
    if (pid == 0) {
        cli_signals_install();
        int ok = cli_interrupted() == 0;
        raise(SIGTERM);
        ok = ok && cli_interrupted() == SIGTERM;
        if (!ok) _exit(3);
        raise(SIGTERM);
        _exit(4); /* not reached if the second signal killed */
    }
    int status = 0;
    waitpid(pid, &status, 0);
    vg_test(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM,
            "first SIGTERM sets the flag, the second kills (status %d)", status);
    cli_ctx_free(&tctx);
    return vg_test_summary("test_config");
}
