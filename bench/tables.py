"""How bench/RESULTS.md shows the results: markdown tables, summaries and plots."""

from __future__ import annotations

from pathlib import Path


def outcome(r: dict) -> str:
    return r.get("error") or r.get("killed") or r.get("status", "?")


def fmt(value: object, digits: int = 1) -> str:
    if value is None:
        return "–"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    if isinstance(value, int):
        return f"{value:,}"
    return str(value)


def table(header: list[str], rows: list[list[object]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(fmt(v).replace("|", "\\|") for v in row) + " |" for row in rows]
    return "\n".join(lines)


def latency(ms: list[float]) -> tuple[float | None, float | None]:
    import statistics
    return (statistics.median(ms), max(ms)) if ms else (None, None)


def plot(path: Path, title: str, xlabel: str, series: dict[str, list[dict]], x: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_t, ax_g) = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, rows in series.items():
        xs = [r[x] for r in rows]
        done = [(r[x], r["time_s"]) for r in rows if r.get("status") == "plan"]
        cut = [(r[x], r.get("time_s") or r["wall_s"]) for r in rows if r.get("status") != "plan"]
        line = ax_t.plot(*zip(*done, strict=True), "o-", label=f"{name}: plan")[0] if done else None
        if cut:
            color = line.get_color() if line else None
            ax_t.plot(*zip(*cut, strict=True), "x", ms=9, color=color, label=f"{name}: none")
        for key, style in (("atoms", "o-"), ("rules", "s--")):
            pts = [(xv, r[key]) for xv, r in zip(xs, rows, strict=True) if r.get(key)]
            if pts:
                ax_g.plot(*zip(*pts, strict=True), style, label=f"{name}: {key}")
    ax_t.set(xlabel=xlabel, ylabel="time (s)", yscale="log", title="time")
    ax_g.set(xlabel=xlabel, ylabel="ground size", yscale="log", title="ground program")
    for ax in (ax_t, ax_g):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
