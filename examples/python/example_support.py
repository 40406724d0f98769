"""What the examples share: writing a figure where the command line asked for it."""
import os


def save_figure(fig, path):
    """Lays out `fig`, writes it to `path` (its folder made if need be) and says where."""
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=120)
    print(f"figure: {path}")
