"""Experiment 6: AdaptiveStiffness (stiffness x (1 - Determinacy)) against uniform springs.

(a) Experiment 3's fairing sweep on the three-ball rotation with adaptive springs; (b) experiment
4's orbit with fairing on (the paper runs it without fairing, so here fairing 10): none, uniform,
adaptive.

    python3 exp6_adaptive.py [--iterations 1,2,5,10,20] [--orbit-fairing 10]
                             [--orbit-revolutions 30] [--grid 48] [--frames 120]
"""
import argparse
import os
import sys

import exp3_fairing
import exp4_orbit
import plots
import runner
import scenes

NAME = 'exp6_adaptive'
TITLE = 'Experiment 6: adaptive against uniform fairing springs'


def build_parser():
    p = runner.parser(__doc__, 'out/experiments')
    p.add_argument('--iterations', help='default %s (--quick: %s)' % (
        exp3_fairing.ITERATIONS, exp3_fairing.QUICK_ITERATIONS))
    p.add_argument('--orbit-fairing', type=int, default=10, help='default %(default)s')
    p.add_argument('--orbit-revolutions', type=float, default=None)
    p.add_argument('--orbit-grid', type=int, default=None)
    return p


def _rot_args(args):
    return argparse.Namespace(**dict(vars(args), scene='rotation'))


def _orbit_args(args):
    return argparse.Namespace(**dict(vars(args), grid=args.orbit_grid, frames=None,
                                     revolutions=args.orbit_revolutions, fairing=0,
                                     checkpoints='10,20,30'))


def scene_configs(args):
    return (exp3_fairing.scene_configs(_rot_args(args)) +
            exp4_orbit.scene_configs(_orbit_args(args)))


def _runs(args):
    ra, oa = _rot_args(args), _orbit_args(args)
    rot = {'uniform': exp3_fairing.fairing_runs(ra), 'adaptive':
           exp3_fairing.fairing_runs(ra, adaptive=True)}
    orbit = {'none': exp4_orbit.orbit_runs(oa, fairing=0),
             'uniform': exp4_orbit.orbit_runs(oa, fairing=args.orbit_fairing, pvd=False),
             'adaptive': exp4_orbit.orbit_runs(oa, fairing=args.orbit_fairing, adaptive=True,
                                               pvd=False)}
    return rot, orbit


def runs(args):
    rot, orbit = _runs(args)
    return ([r for v in rot.values() for _, _, r in v] +
            [r for v in orbit.values() for _, r in v])


def report(args, results):
    rot, orbit = _runs(args)
    ms = runner.methods(args)
    its = exp3_fairing.iterations(args)
    end, mean = {}, {}
    for kind, lst in rot.items():
        for it, m, run in lst:
            s = runner.summary(runner.get(results, run))
            end[(kind, it, m)], mean[(kind, it, m)] = s['mean_rev'], s['mean']
    for m in ms:  # no fairing: the same run for both
        if ('uniform', 0, m) in end:
            end[('adaptive', 0, m)] = end[('uniform', 0, m)]
            mean[('adaptive', 0, m)] = mean[('uniform', 0, m)]
    rows = [[kind, it] + [end[(kind, it, m)] for m in ms] + [mean[(kind, it, m)] for m in ms]
            for kind in ('uniform', 'adaptive') for it in its]
    runner.write_csv(os.path.join(args.out, NAME + '_rotation.csv'),
                     ['springs', 'fairing'] + ['end_mean_err_' + m for m in ms] +
                     ['mean_err_' + m for m in ms], rows)
    orows, otable = [], []
    for kind, lst in orbit.items():
        for m, run in lst:
            r = runner.get(results, run)
            s = runner.summary(r)
            orows.append([kind, m, s['mean_rev'], s['mean'], s['max'],
                          float(r['min_angle_p1'][-1])])
    runner.write_csv(os.path.join(args.out, NAME + '_orbit.csv'),
                     ['springs', 'method', 'end_mean_err', 'mean_err', 'max_err',
                      'min_angle_p1_end'], orows)
    okinds = list(orbit)
    for m in ms:
        cells = [scenes.METHOD_LABEL[m]]
        for kind in okinds:
            row = [o for o in orows if o[0] == kind and o[1] == m][0]
            cells += ['%s / %s' % (runner.fmt_err(row[2]), runner.fmt_err(row[3]))]
        otable.append(cells)

    fig, axes = plots.figure(2, 1, width=4.4, height=3.3)
    for m in ms:
        for kind, ls in (('uniform', '-'), ('adaptive', '--')):
            st = plots.method_style(m, linestyle=ls)
            if kind == 'adaptive':
                st['label'] = None
                st['markerfacecolor'] = 'none'
            axes[0].plot(its, [end[(kind, it, m)] for it in its], **st)
            axes[1].plot(its, [mean[(kind, it, m)] for it in its], **st)
    axes[0].set_title('rotation, after the last revolution', fontsize=10)
    axes[1].set_title('rotation, mean over all frames', fontsize=10)
    for ax in axes:
        ax.set_xlabel('fairing iterations (solid uniform, dashed adaptive)')
        ax.set_ylabel('mean vertex error (% sigma)')
        ax.set_yscale('log')
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    files = [plots.save(fig, os.path.join(args.out, NAME + '.png'))]
    header = ['fairing'] + ['%s uniform / adaptive (end)' % m for m in ms]
    table = [[str(it)] + ['%s / %s' % (runner.fmt_err(end[('uniform', it, m)]),
                                       runner.fmt_err(end[('adaptive', it, m)])) for m in ms]
             for it in its]
    header2 = ['fairing'] + ['%s uniform / adaptive (mean)' % m for m in ms]
    table2 = [[str(it)] + ['%s / %s' % (runner.fmt_err(mean[('uniform', it, m)]),
                                        runner.fmt_err(mean[('adaptive', it, m)])) for m in ms]
              for it in its]
    rc, oc = scene_configs(args)
    md = ['## ' + TITLE, '',
          '(a) Scene `rotation`, %g rev x %d frames/rev, grid %d: mean vertex error (%% sigma) '
          'after the last revolution and averaged over all frames, uniform / adaptive springs.'
          % (rc['revolutions'], rc['frames'], rc['grid']), '',
          runner.markdown_table(header, table), '', runner.markdown_table(header2, table2), '',
          '(b) Scene `orbit`, %g rev x %d frames/rev, grid %d: error after %g revolutions / '
          'mean over all frames, %% sigma; fairing none, %d uniform, %d adaptive.' % (
              oc['revolutions'], oc['frames'], oc['grid'], oc['revolutions'],
              args.orbit_fairing, args.orbit_fairing), '',
          runner.markdown_table(['method'] + ['%s' % k for k in okinds], otable), '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files)


if __name__ == '__main__':
    runner.standalone(sys.modules[__name__])
