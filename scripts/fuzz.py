"""Fuzzing of the scene reader and option parsing: mutates the shipped scenes
(deleted, duplicated and truncated lines, values replaced by odd tokens,
random bytes, deep nesting, odd command-line options) and runs mpsfloat on
each for a bounded time. A crash (a signal, or a sanitizer report) or a hang
is a failure; the offending input is saved to tests/fuzz/ so that it stays a
regular test. Usage: fuzz.py EXE [--seconds N] [--seed S] [--corpus-only]"""
import argparse, glob, os, random, shutil, subprocess, sys, tempfile, time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
TOKENS = ["abc", "-1", "0", "1e308", "-1e308", "nan", "inf", "", "[]", "{}", "[1, 2, 3, 4, 5]", "[[1, 2], [3]]",
          "x" * 5000, "\u221e", "'quoted'", "\"", "&a 1", "*a", "!!binary AA==", "true", "2147483648", "1e-300",
          "{min: [0, 0], max: [1, 1]}", "- 1", "? x", "|", ">", "%TAG", "0x10", "1_000"]
OPTS = [["-spacing", "0"], ["-spacing", "1e-7"], ["-end_time", "-1"], ["-fluid_0_min", "a,b"], ["-walls_0_type", "x"],
        ["-gravity", "1,2,3,4"], ["-dimension", "4"], ["-probes_0_name", ""], ["-bodies_0_mass", "-1"],
        ["-checkpoint_keep", "0"], ["-radius_n", "1e9"], ["-courant", "nan"], ["-output_interval", "1e-12"]]


def mutate(text, rnd):
    lines = text.splitlines()
    op = rnd.randrange(8)
    if op == 0 and lines:
        del lines[rnd.randrange(len(lines))]
    elif op == 1 and lines:
        i = rnd.randrange(len(lines))
        lines.insert(i, lines[i])
    elif op == 2 and lines:
        i = rnd.randrange(len(lines))
        if ":" in lines[i]:
            k = lines[i].split(":", 1)[0]
            lines[i] = f"{k}: {rnd.choice(TOKENS)}"
    elif op == 3:
        return text[: rnd.randrange(len(text) + 1)]
    elif op == 4:
        b = bytearray(text.encode())
        for _ in range(rnd.randint(1, 8)):
            if b:
                b[rnd.randrange(len(b))] = rnd.randrange(1, 256)
        return b.decode("latin-1")
    elif op == 5:
        d = rnd.randint(10, 3000)
        lines.append("deep: " + "[" * d + "1" + "]" * d)
    elif op == 6 and lines:
        i = rnd.randrange(len(lines))
        lines[i] = " " * rnd.randint(0, 7) + lines[i].lstrip()
    elif op == 7:
        lines.append(f"{rnd.choice(['fluid', 'walls', 'probes', 'bodies', 'damping'])}:\n  - {{{rnd.choice(['min', 'max', 'type', 'name', 'at'])}: {rnd.choice(TOKENS)}}}")
    return "\n".join(lines) + "\n"


def run(exe, scene, opts, out, timeout, env):
    cmd = [exe, "-scene", scene, "-output_dir", out, "-overwrite", "-quiet", "-end_time", "1e-3",
           "-max_particles", "2e5"] + opts
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return "hang", ""
    bad = r.returncode < 0 or r.returncode not in (0, 1, 2) or "Sanitizer" in r.stderr or "runtime error" in r.stderr
    return ("crash" if bad else "ok"), r.stderr[-3000:]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("--seconds", type=float, default=60)
    ap.add_argument("--seed", type=int, default=int(time.time()))
    ap.add_argument("--corpus-only", action="store_true")
    ap.add_argument("--timeout", type=float, default=60)
    a = ap.parse_args()
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0:abort_on_error=0", UBSAN_OPTIONS="print_stacktrace=1")
    work = tempfile.mkdtemp()
    corpus = sorted(glob.glob(os.path.join(ROOT, "tests", "fuzz", "*.yaml")))
    failures = 0
    for f in corpus:  # the fixed corpus first: odd cases found before
        first = open(f, encoding="latin-1").readline()
        opts = first[2:].split() if first.startswith("#!") else []  # '#! options' on the first line
        verdict, err = run(a.exe, f, opts, os.path.join(work, "out"), a.timeout, env)
        print(f"corpus {os.path.basename(f)}: {verdict}")
        if verdict != "ok":
            failures += 1
            print(err)
    if not a.corpus_only:
        rnd = random.Random(a.seed)
        seeds = sorted(glob.glob(os.path.join(ROOT, "input", "*.yaml"))) + sorted(glob.glob(os.path.join(ROOT, "tests", "data", "*.yaml")))
        t0, n = time.time(), 0
        print(f"fuzzing for {a.seconds:.0f} s, seed {a.seed}")
        while time.time() - t0 < a.seconds:
            text = open(rnd.choice(seeds)).read()
            for _ in range(rnd.randint(1, 4)):
                text = mutate(text, rnd)
            opts = rnd.choice(OPTS) if rnd.random() < 0.3 else []
            scene = os.path.join(work, "scene.yaml")
            with open(scene, "w", encoding="latin-1", errors="replace") as g:  # bytes as they are
                g.write(text)
            verdict, err = run(a.exe, scene, opts, os.path.join(work, "out"), a.timeout, env)
            n += 1
            if verdict != "ok":
                failures += 1
                keep = os.path.join(ROOT, "tests", "fuzz", f"found_{a.seed}_{n}.yaml")
                with open(keep, "w", encoding="latin-1", errors="replace") as g:
                    g.write(("#! " + " ".join(opts) + "\n" if opts else "") + text)
                print(f"{verdict}: saved {keep}\n{err}")
        print(f"{n} inputs, {failures} failures")
    shutil.rmtree(work, ignore_errors=True)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
