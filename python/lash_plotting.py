"""What every lash figure script shares: exit statuses, the matplotlib set-up, the axis style, the
atomic PNG write and the loop that draws a list of figures.

The scripts (lash_figures.py, lash_identify_figures.py, lash_stability_map.py, ...) live in one folder
(python/ in the source tree, share/lash when installed) and import this module from beside them.

Exit statuses of a figure script: 0 every requested figure written; 1 unexpected failure while
drawing (the other figures are still drawn); 2 usage or configuration error (nothing is written).
"""

import os
import sys

EXIT_OK = 0
EXIT_FAIL = 1
EXIT_USAGE = 2

RC_PARAMS = {
    "font.size": 10, "axes.titlesize": 11, "figure.titlesize": 12,
    "legend.framealpha": 0.9, "agg.path.chunksize": 20000,
}


def import_pyplot(prog, dpi):
    """matplotlib.pyplot on the Agg backend with lash's rc parameters, or None after printing why
    (the caller then exits with EXIT_FAIL)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except Exception as exc:  # environment problem
        print("%s: error: cannot import matplotlib: %s" % (prog, exc), file=sys.stderr)
        return None
    matplotlib.rcParams.update(dict(RC_PARAMS, **{"savefig.dpi": dpi}))
    return plt


def style_axes(ax, xlabel, ylabel):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)


def save_as(fig, final, dpi=None):
    """Write `fig` to the PNG `final` through a temporary file in the same folder, renamed at the
    end, so a failure leaves neither a partial file nor the temporary one. Returns `final`."""
    folder, name = os.path.split(final)
    tmp = os.path.join(folder, ".%s.tmp%d" % (name, os.getpid()))
    try:
        kwargs = {"format": "png"}
        if dpi is not None:
            kwargs["dpi"] = dpi
        fig.savefig(tmp, **kwargs)
        os.replace(tmp, final)
    finally:
        if os.path.exists(tmp):
            try:
                os.remove(tmp)
            except OSError:
                pass
    return final


def save(fig, out_dir, stem, dpi):
    """save_as(fig, out_dir/stem.png)."""
    return save_as(fig, os.path.join(out_dir, stem + ".png"), dpi)


def prepare_out_dir(out_dir):
    """Create `out_dir` if needed; an error message (str) when it cannot be created or written,
    else None."""
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as exc:
        return "cannot create output folder %s: %s" % (out_dir, exc)
    if not os.access(out_dir, os.W_OK):
        return "output folder is not writable: %s" % out_dir
    return None


def draw_all(plt, jobs, out_dir, dpi, prog):
    """Draw and save each (stem, draw) of `jobs`, where draw() returns a figure. A figure that fails
    is reported on stderr and the others are still drawn. Returns EXIT_OK or EXIT_FAIL."""
    status = EXIT_OK
    for stem, draw in jobs:
        fig = None
        try:
            fig = draw()
            print("wrote %s" % save(fig, out_dir, stem, dpi))
            sys.stdout.flush()
        except Exception as exc:
            print("%s: error: drawing %s failed: %s: %s" % (prog, stem, type(exc).__name__, exc),
                  file=sys.stderr)
            status = EXIT_FAIL
        finally:
            if fig is not None:
                plt.close(fig)
    return status
