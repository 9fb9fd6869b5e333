"""Image comparison: small, fast versions of experiment 2 (the three-ball rotation) and of the
attribute-advection rendering, one method per test.

    TestExperimentImages.py rotation|attributes normal|total|curvature|rigid

Rotation scene, grid 32 (1276 vertices), 48 frames per revolution, a third of a revolution
(the shape is back, the material has turned by 120 degrees), default
tracker settings. 'rotation': the final mesh coloured by its vertex error (0..50 % sigma), with
edges; 'attributes': the painted contour given as the tracker's Surface input, final mesh with its
carried stripes (point scalars) and checker texture (carried texture coordinates). The image is
written to $SURFACETRACKING_TEST_OUTPUT/TestExperiment<Kind><Method>.png and compared by vtkTesting
(threshold 0.15) with Testing/Data/Baseline/ of the same name; a missing baseline fails (look at
the image, then copy it there). A few numbers are checked too, so that a wrong image cannot pass
for the right reason.
"""
import os
import sys

import render  # Examples/experiments (on PYTHONPATH)

render.ensure_display()

import numpy as np  # noqa: E402

import attributes  # noqa: E402
import exp2_rotation  # noqa: E402
import runner  # noqa: E402
import scenes  # noqa: E402

SIZE = dict(grid=32, frames=48, revolutions=1.0 / 3.0)


def main(kind, method):
    name = 'TestExperiment%s%s' % (kind.capitalize(), method.capitalize())
    out = os.environ.get('SURFACETRACKING_TEST_OUTPUT', '/tmp')
    baseline = os.path.join(os.environ['SURFACETRACKING_BASELINE_DIR'], name + '.png')
    os.makedirs(out, exist_ok=True)
    image = os.path.join(out, name + '.png')
    run = runner.make_run('rotation', method, paint=(kind == 'attributes'), **SIZE)
    r = runner.run_one(run)
    s = runner.summary(r)
    print('%s: %d vertices, mean error over frames %.3f %% sigma, end %.3f %%'
          % (r['label'], r['n_vertices'], s['mean'], s['mean_rev']))
    failures = []
    if not np.isfinite(r['final']).all():
        failures.append('non-finite output points')
    if kind == 'rotation':
        panels, lut = render.error_panels([r], [scenes.METHOD_LABEL[method]],
                                          exp2_rotation.ERROR_RANGE)
        cam = render.camera_for(r['bounds'], azimuth=-30, elevation=40, zoom=2.0)
        render.render_panels(panels, image, panel_size=(300, 260), camera=cam,
                             scalar_bar=dict(lut=lut, title='error\n% sigma'), title_size=13)
    else:
        attributes.check_passed_through(r)
        mis = attributes.stripe_mismatch(r)
        print('stripe mismatch %.1f %%' % (100 * mis))
        if method == 'rigid' and mis > 0.12:  # measured 5.9 % (normal velocity: 51 %)
            failures.append('rigid completion: %.1f %% of the vertices carry the wrong stripe'
                            % (100 * mis))
        if method == 'normal' and mis < 0.2:
            failures.append('normal velocity: only %.1f %% wrong stripes (should smear)'
                            % (100 * mis))
        panels, cols = attributes.panels({method: r}, initial=None)
        panels = [panels[1], panels[3]]  # this method's stripes and texture (not the initial)
        panels[0]['title'] = scenes.METHOD_LABEL[method]
        render.render_panels(panels, image, panel_size=(260, 230), cols=2,
                             camera=attributes.camera(r), title_size=13)
    print('image: %s' % image)
    ok, message = render.compare(image, baseline, out)
    if ok:
        print(message)
    else:
        failures.append(message)
    for f in failures:
        print('FAILED  ' + f)
    return 1 if failures else 0


if __name__ == '__main__':
    if len(sys.argv) != 3 or sys.argv[1] not in ('rotation', 'attributes') or \
            sys.argv[2] not in scenes.METHOD_NAMES:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
