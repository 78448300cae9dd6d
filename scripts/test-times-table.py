#!/usr/bin/env python3
"""The tests of an earlier CI against a later one: each test of BEFORE_DEV_LOG (ctest's output of the dev suite of the
earlier tree) with its time there, its time in the later tree's dev, asan and arm64 runs (the ctest.log files that
scripts/test.sh leaves under AFTER_ROOT/build/PRESET/ with AUTOLAND_TEST_BRIEF=1), the stages it ran in before and runs
in now, and the tests that run nowhere now. docs/testing.md's table came from it.
Usage: scripts/test-times-table.py BEFORE_DEV_LOG AFTER_ROOT ASAN_TESTS
  ASAN_TESTS: the names of every test the asan build has, one a line (ctest --preset asan -N), for where a test ran
  before: the earlier asan stage ran them all."""
import re, sys, collections
line_re = re.compile(r'^\s*\d+/\d+ Test\s+#\d+: (\S+) .*?(Passed|Failed|\*\*\*Skipped|Not Run)\s+([0-9.]+) sec')
def read(path):
    out = {}
    try:
        for l in open(path):
            m = line_re.match(l)
            if m: out[m.group(1)] = (float(m.group(3)), m.group(2))
    except FileNotFoundError:
        pass
    return out
before = read(sys.argv[1])
root = sys.argv[2]
asan_built = set(l.strip() for l in open(sys.argv[3]))  # every test the asan build has (ctest -N)
dev = read(root + '/build/dev/ctest.log')
asan = read(root + '/build/asan/ctest.log')
arm = read(root + '/build/arm64/ctest.log')
# The tests that the tiers' change (2026-12-23) split into parts.
parts = {
  'cli.mission.rubble': ['cli.mission.rubble', 'cli.mission.same-seed', 'cli.mission.bad-input', 'cli.mission.kill'],
  'cli.mission.city_stereo': ['cli.mission.city', 'cli.mission.situations', 'cli.mission.stereo-frames',
                              'cli.mission.stereo-confirm-rubble', 'cli.mission.stereo-confirm-city'],
  'cli.kill_resume': ['cli.kill_resume.render', 'cli.kill_resume.shards', 'cli.kill_resume.outputs'],
}
def where(n):
    w = []
    if n in dev: w.append('dev')
    if n in asan: w.append('asan')
    if n in arm: w.append('arm64')
    return w
rows = []
for name, (t, st) in sorted(before.items(), key=lambda kv: -kv[1][0]):
    news = parts.get(name, [name])
    after = sum(dev[n][0] for n in news if n in dev)
    missing = [n for n in news if n not in dev]
    stages = sorted(set(s for n in news for s in where(n)), key=['dev', 'asan', 'arm64'].index)
    label = ', '.join(news) if len(news) > 1 else ''
    rows.append((name, t, after if not missing else None, stages, label,
                 sum(asan[n][0] for n in news if n in asan) if any(n in asan for n in news) else None,
                 sum(arm[n][0] for n in news if n in arm) if any(n in arm for n in news) else None))
print('| test (CI before) | ran in | dev before (s) | dev after (s) | asan after (s) | arm64 after (s) | runs now in | as |')
print('|---|---|---|---|---|---|---|---|')
for name, t, a, st, label, sa, sr in rows:
    f = lambda x: '-' if x is None else f'{x:.2f}'
    # Before, the asan stage ran every test its build has (not the allocation counter nor the PCL comparison), and
    # the arm64 stage the onboard suite, whose set of tests is the same now.
    was = ['dev'] + (['asan'] if any(n in asan_built for n in parts.get(name, [name])) else []) + (['arm64'] if sr is not None else [])
    print(f'| {name} | {" ".join(was)} | {t:.2f} | {f(a)} | {f(sa)} | {f(sr)} | {" ".join(st) if st else "**nowhere**"} | {label} |')
new = sorted(set(dev) - set(before) - set(n for v in parts.values() for n in v))
if new:
    print()
    print('New tests: ' + ', '.join(f'{n} ({dev[n][0]:.2f} s, {" ".join(where(n))})' for n in new))
dropped = [r[0] for r in rows if not r[3] or r[2] is None]
print()
print(f'{len(before)} tests before; {len(dropped)} of them run nowhere now' + (': ' + ', '.join(dropped) if dropped else ''))
