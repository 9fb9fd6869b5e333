"""Experiment 3 (paper Fig. 7): error on the three-ball rotation vs fairing iterations.

For each method and each fairing count (default 0, 1, 2, 5, 10, 20 passes per step, uniform
springs): the mean vertex error after 3 revolutions (the paper's measure) and averaged over all
frames. Curvature invariance is run with the default row weights and with the paper's equal
weights.

    python3 exp3_fairing.py [--iterations 0,1,2,5,10,20] [--grid 48] [--frames 120]
"""
import os
import sys

import plots
import runner
import scenes

NAME = 'exp3_fairing'
TITLE = 'Experiment 3: error vs fairing iterations (paper Fig. 7)'
ITERATIONS = '0,1,2,5,10,20'
QUICK_ITERATIONS = '0,10'


def iterations(args):
    return runner.ints(runner.option(args, 'iterations', ITERATIONS, QUICK_ITERATIONS))


def build_parser():
    p = runner.parser(__doc__, 'out/experiments')
    p.add_argument('--iterations', help='default %s (--quick: %s)' % (ITERATIONS, QUICK_ITERATIONS))
    p.add_argument('--scene', default='rotation', help='default %(default)s')
    return p


def scene_configs(args):
    return scenes.configs(args, [args.scene])


PAPER = 'curvature_paper'  # curvature invariance with the paper's equal weights


def variants(args, paper=True):
    ms = runner.methods(args)
    return ms + ([PAPER] if paper and 'curvature' in ms else [])


def variant_label(v):
    return ('curvature invariance, equal weights (paper)' if v == PAPER
            else scenes.METHOD_LABEL[v])


def variant_style(v):
    if v == PAPER:
        return plots.method_style('curvature', linestyle='--', markerfacecolor='none',
                                  label=variant_label(v))
    return plots.method_style(v)


def fairing_runs(args, adaptive=False, paper=False):
    """(iterations, variant, run) for every fairing count and method (and, with `paper`,
    curvature invariance with the paper's equal weights)."""
    cfg = scene_configs(args)[0]
    out = []
    for it in iterations(args):
        if adaptive and it == 0:
            continue  # no fairing: adaptive or not is the same run
        for v in variants(args, paper):
            params = dict(FairingIterations=it)
            if adaptive:
                params['AdaptiveStiffness'] = True
            if v == PAPER:
                params.update(scenes.PAPER_WEIGHTS)
            m = 'curvature' if v == PAPER else v
            out.append((it, v, runner.make_run(cfg['name'], m, cfg=cfg, params=params)))
    return out


def runs(args):
    return [r for _, _, r in fairing_runs(args, paper=True)]


def report(args, results):
    its = iterations(args)
    ms = variants(args)
    end, mean = {}, {}
    for it, m, run in fairing_runs(args, paper=True):
        s = runner.summary(runner.get(results, run))
        end[(it, m)], mean[(it, m)] = s['mean_rev'], s['mean']
    rows = [[it] + [end[(it, m)] for m in ms] + [mean[(it, m)] for m in ms] for it in its]
    runner.write_csv(os.path.join(args.out, NAME + '.csv'),
                     ['fairing'] + ['end_mean_err_' + m for m in ms] +
                     ['mean_err_' + m for m in ms], rows)
    fig, axes = plots.figure(2, 1, width=4.4, height=3.3)
    for m in ms:
        axes[0].plot(its, [end[(it, m)] for it in its], **variant_style(m))
        axes[1].plot(its, [mean[(it, m)] for it in its], **variant_style(m))
    cfg = scene_configs(args)[0]
    axes[0].set_title('after %g revolutions' % cfg['revolutions'], fontsize=10)
    axes[1].set_title('mean over all frames', fontsize=10)
    for ax in axes:
        ax.set_xlabel('fairing iterations per step')
        ax.set_ylabel('mean vertex error (% sigma)')
        ax.set_yscale('log')
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    files = [plots.save(fig, os.path.join(args.out, NAME + '.png'))]
    short = {PAPER: 'curvature, equal w.'}
    header = ['fairing'] + ['%s (end)' % short.get(m, m) for m in ms] + \
        ['%s (mean)' % short.get(m, m) for m in ms]
    table = [[str(it)] + [runner.fmt_err(end[(it, m)]) for m in ms] +
             [runner.fmt_err(mean[(it, m)]) for m in ms] for it in its]
    md = ['## ' + TITLE, '',
          'Scene `%s`, %g revolutions x %d frames/rev, grid %d, uniform springs (stiffness %g); '
          '"curvature, equal w." is curvature invariance with the paper\'s equal row weights '
          '(TotalVelocityWeight = CurvatureWeight = 1), "curvature" the default weights. '
          'Mean vertex error in %% sigma after the last revolution (**end**, the paper\'s Fig. 7 '
          'measure) and averaged over all frames (**mean**).' % (
              cfg['name'], cfg['revolutions'], cfg['frames'], cfg['grid'],
              scenes.TRACKER_DEFAULTS['FairingStiffness']), '',
          runner.markdown_table(header, table), '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files)


if __name__ == '__main__':
    runner.standalone(sys.modules[__name__])
