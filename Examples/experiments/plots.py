"""matplotlib (Agg) helpers shared by the experiments."""
import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

import scenes  # noqa: E402

COLOR = {'normal': '#7f7f7f', 'total': '#ff7f0e', 'curvature': '#1f77b4', 'rigid': '#2ca02c',
         'band': '#d62728'}
MARKER = {'normal': 'v', 'total': 's', 'curvature': 'o', 'rigid': 'D', 'band': '^'}


def figure(ncols=1, nrows=1, width=5.2, height=3.4):
    fig, axes = plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows),
                             squeeze=False)
    return fig, axes.ravel()


def method_style(m, **kw):
    d = dict(color=COLOR[m], marker=MARKER[m], label=scenes.METHOD_LABEL[m], markersize=4)
    d.update(kw)
    return d


def save(fig, path, dpi=90):
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def log_positive(ax, values):
    """Log y axis when every plotted value is positive."""
    if len(values) and min(values) > 0:
        ax.set_yscale('log')
