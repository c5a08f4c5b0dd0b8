#!/usr/bin/env python3
"""Summaries of benchmark_tables CSV files (one or several, e.g. the <= 40k run and --large):

  summarize_tables.py A.csv [B.csv ...]               the README's Tables 1 and 2 (Markdown)
  summarize_tables.py --iterations A.csv [...]        per configuration: median and max of the
                                                      iterations, runs over 25, stop reasons
  summarize_tables.py --init A.csv [...]              init phases against the iso+shear Newton
                                                      run, meshes above 10k faces
  summarize_tables.py --compare BEFORE.csv AFTER.csv  run by run: iterations, final energy,
                                                      theta, time
Python 3, no dependencies."""
import csv
import statistics
import sys


def load(files):
    rows = []
    for f in files:
        with open(f) as h:
            rows += list(csv.DictReader(h))
    return rows


def by_model(rows):
    models = {}
    for r in rows:
        models.setdefault(r['model'], {})[r['configuration']] = r
    return sorted(models.items(), key=lambda m: int(next(iter(m[1].values()))['faces']))


def f(r, key, digits):
    return f"{float(r[key]):.{digits}f}" if r is not None else ""


def tables(rows):
    print("Table 1 (lambda = 10):\n")
    print("| model | #tri | iso theta | iso tau | it | total s | iso+shear theta | iso+shear tau | it | Hess s/it | solve s/it | total s | init s |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for model, c in by_model(rows):
        a, b = c.get('iso'), c.get('iso+shear')
        any_row = a or b
        if any_row is None:
            continue
        print(f"| {model} | {any_row['faces']} | {f(a,'theta',2)} | {f(a,'tau',3)} | {a['iterations'] if a else ''} | {f(a,'optimization_seconds',2)} | "
              f"{f(b,'theta',2)} | {f(b,'tau',3)} | {b['iterations'] if b else ''} | {f(b,'hessian_seconds_per_iteration',3)} | "
              f"{f(b,'solve_seconds_per_iteration',3)} | {f(b,'optimization_seconds',2)} | {f(any_row,'init_seconds',2)} |")
    print("\nTable 2 (lambda = 10):\n")
    print("| model | #tri | MIPS theta | k | it | total s | MIPS+shear theta | k | it | total s | smooth+shear theta | k | it | Hess s/it | solve s/it | total s |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for model, c in by_model(rows):
        a, b, s = c.get('mips'), c.get('mips+shear'), c.get('smooth+shear')
        any_row = a or b or s
        if any_row is None:
            continue
        print(f"| {model} | {any_row['faces']} | {f(a,'theta',2)} | {f(a,'k',3)} | {a['iterations'] if a else ''} | {f(a,'optimization_seconds',2)} | "
              f"{f(b,'theta',2)} | {f(b,'k',3)} | {b['iterations'] if b else ''} | {f(b,'optimization_seconds',2)} | "
              f"{f(s,'theta',2)} | {f(s,'k',3)} | {s['iterations'] if s else ''} | {f(s,'hessian_seconds_per_iteration',3)} | "
              f"{f(s,'solve_seconds_per_iteration',3)} | {f(s,'optimization_seconds',2)} |")


def iterations(rows):
    configs = {}
    for r in rows:
        configs.setdefault(r['configuration'], []).append(r)
    print("| configuration | runs | median it | max it | over 25 | at the limit | stopped by |")
    print("|---|---:|---:|---:|---:|---:|---|")
    for name, runs in configs.items():
        its = [int(r['iterations']) for r in runs]
        worst = max(runs, key=lambda r: int(r['iterations']))
        stops = {}
        for r in runs:
            stop = r['stop'].split(' (')[0]  # the criterion, without its formula
            stops[stop] = stops.get(stop, 0) + 1
        print(f"| {name} | {len(runs)} | {statistics.median(its):g} | {max(its)} ({worst['model']}) | {sum(i > 25 for i in its)} | "
              f"{sum(r['stop'].startswith('iteration limit') for r in runs)} | {', '.join(f'{k} {v}' for k, v in sorted(stops.items()))} |")


def init(rows):
    print("| model | #tri | field s | cut s | space s | layout s | init s | iso+shear Newton s | init / Newton |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for model, c in by_model(rows):
        r = c.get('iso+shear')
        if r is None or int(r['faces']) <= 10000:
            continue
        ratio = float(r['init_seconds']) / max(float(r['optimization_seconds']), 1e-9)
        print(f"| {model} | {r['faces']} | {f(r,'field_seconds',2)} | {f(r,'cut_seconds',2)} | {f(r,'space_seconds',2)} | "
              f"{f(r,'layout_seconds',2)} | {f(r,'init_seconds',2)} | {f(r,'optimization_seconds',2)} | {ratio:.2f} |")


def compare(before, after):
    a = {(r['model'], r['configuration']): r for r in before}
    b = {(r['model'], r['configuration']): r for r in after}
    print("| configuration | model | it before | it after | (E_after - E_before) / E | theta before | theta after | s before | s after |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for k in sorted(set(a) & set(b), key=lambda k: (k[1], k[0])):
        x, y = a[k], b[k]
        ex, ey = float(x['final_energy']), float(y['final_energy'])
        print(f"| {k[1]} | {k[0]} | {x['iterations']} | {y['iterations']} | {(ey - ex) / ex:+.1e} | {f(x,'theta',3)} | {f(y,'theta',3)} | "
              f"{f(x,'optimization_seconds',2)} | {f(y,'optimization_seconds',2)} |")


if __name__ == '__main__':
    args = sys.argv[1:]
    if not args or args[0] in ('-h', '--help'):
        print(__doc__)
    elif args[0] == '--iterations':
        iterations(load(args[1:]))
    elif args[0] == '--init':
        init(load(args[1:]))
    elif args[0] == '--compare' and len(args) == 3:
        compare(load([args[1]]), load([args[2]]))
    else:
        tables(load(args))
