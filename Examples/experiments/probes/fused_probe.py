"""Probe (not part of run_all): one scene, one length, one grid, and a list of runs given as JSON
tracker parameters (plus "method", default rigid, and "frames", default 120); prints mean over
frames / end / max, % sigma. RESULTS.md's fused-rotation target table, e.g.

    python3 fused_probe.py fused_rotation 1 48 '{}' '{"FairingIterations":0}' '{"CompletionThreshold":3.0}'
"""
import sys, json, time
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
import runner
scene = sys.argv[1]; rev = float(sys.argv[2]); grid = int(sys.argv[3])
for spec in sys.argv[4:]:
    params = json.loads(spec) if spec.startswith('{') else {}
    method = params.pop('method', 'rigid')
    frames = params.pop('frames', 120)
    t0 = time.time()
    r = runner.run_one(runner.make_run(scene, method, grid=grid, frames=frames, revolutions=rev, params=params))
    s = runner.summary(r)
    print('%s %s g%d rev%g %s %s: n=%d mean %.3f end %.3f max %.3f  status %s  %.0fs' % (scene, method, grid, rev, frames, params, r['n_vertices'], s['mean'], s['mean_rev'], s['max'], r['status'], time.time()-t0), flush=True)
