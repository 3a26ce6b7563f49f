#!/usr/bin/env python3
"""Writes small fuzz seeds (corpus/<target>/) cut from the crate's shipped files (seed-*, committed)
and from ../shared/testdata beside the checkout (td-*, never committed: the project keeps no copy
of that data). Run from fuzz/: python3 make-seeds.py"""
import glob, gzip, os, re, shutil

ROOT = '..'
TD = os.path.join(ROOT, '..', 'shared', 'testdata')


def write(dst, text):
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    with open(dst, 'w') as f:
        f.write(text)
    print(dst, len(text))


def read(src):
    op = gzip.open if src.endswith('.gz') else open
    with op(src, 'rt', errors='replace') as f:
        return re.sub(r'<!--.*?-->\s*', '', f.read(), flags=re.S)


def net_slice(src, dst, n_edges):
    t = read(src)
    head = t[:t.index('<edge')]
    edges = re.findall(r'    <edge .*?</edge>\n', t, flags=re.S)[:n_edges]
    junc = re.findall(r'    <junction [^\n]*\n', t)[:1]
    write(dst, head + ''.join(edges) + ''.join(junc) + '</net>\n')


def fcd_slice(src, dst, n, skip=0):
    t = read(src)
    head = t[:t.index('<timestep')]
    steps = re.findall(r'    <timestep .*?(?:</timestep>\n|/>\n)', t, flags=re.S)[skip:skip + n]
    write(dst, head + ''.join(steps) + '</fcd-export>\n')


def obs_slice(src, dst, n):
    lines = open(src, errors='replace').read().splitlines(True)
    i = next(k for k, l in enumerate(lines) if 'END OF HEADER' in l) + 1
    v3 = lines[0][5] == '3'
    out, ep = lines[:i], 0
    for l in lines[i:]:
        if v3:
            start = l.startswith('>')
        else:
            start = len(l) > 29 and l[0] == ' ' and l[3] == ' ' and l[28] in '0123456' \
                and l[1:3].strip().isdigit()
        if start:
            ep += 1
            if ep > n:
                break
        out.append(l)
    write(dst, ''.join(out))


def nav_slice(src, dst, n):
    lines = open(src).read().splitlines(True)
    i = next(k for k, l in enumerate(lines) if 'END OF HEADER' in l) + 1
    write(dst, ''.join(lines[:i + 8 * n]))


net_slice(f'{ROOT}/maps/intersection.net.xml', 'corpus/fuzz_net/seed-intersection.net.xml', 6)
net_slice(f'{ROOT}/maps/curved.net.xml', 'corpus/fuzz_net/seed-curved.net.xml', 4)
net_slice(f'{ROOT}/maps/grid.net.xml', 'corpus/fuzz_net/seed-grid.net.xml', 5)
fcd_slice(f'{ROOT}/traces/intersection.fcd.xml', 'corpus/fuzz_fcd/seed-intersection.fcd.xml', 4)
fcd_slice(f'{ROOT}/traces/curved.fcd.xml', 'corpus/fuzz_fcd/seed-curved.fcd.xml', 3, 100)
fcd_slice(f'{ROOT}/traces/grid.fcd.xml.gz', 'corpus/fuzz_fcd/seed-grid.fcd.xml', 2, 300)
for f in glob.glob(f'{ROOT}/tests/data/sumo/*.xml'):
    b = os.path.basename(f)
    shutil.copy(f, f"corpus/{'fuzz_fcd' if 'fcd' in b else 'fuzz_net'}/seed-{b}")
for f in glob.glob(f'{ROOT}/tests/data/rinex/*'):
    b = os.path.basename(f)
    shutil.copy(f, f"corpus/{'fuzz_rinex_nav' if b.startswith('nav') else 'fuzz_rinex_obs'}/seed-{b}")
if os.path.isdir(TD):
    r = f'{TD}/rinex'
    obs_slice(f'{r}/rtklib_0759/07590920.05o', 'corpus/fuzz_rinex_obs/td-0759-v2.10.obs', 2)
    obs_slice(f'{r}/nya1_2024124/NYA100NOR_S_20241240000_01H_30S_MO.rnx',
              'corpus/fuzz_rinex_obs/td-nya1-v3.05.obs', 1)
    nav_slice(f'{r}/rtklib_0759/07590920.05n', 'corpus/fuzz_rinex_nav/td-0759-v2.10.nav', 3)
    nav_slice(f'{r}/nya1_2024124/NYA100NOR_S_20241240000_01D_GN.rnx',
              'corpus/fuzz_rinex_nav/td-nya1-v3.05.nav', 3)
    n = f'{TD}/sumo-nets'
    net_slice(f'{n}/sumo-tests_lefthand_v0.27.net.xml', 'corpus/fuzz_net/td-lefthand-v0.27.net.xml', 4)
    net_slice(f'{n}/sumo-rl_RESCO_cologne1_v1.9_utm32.net.xml', 'corpus/fuzz_net/td-cologne-utm.net.xml', 3)
else:
    print('note: ../shared/testdata not found: td-* seeds not written')
