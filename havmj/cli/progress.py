"""Progress on stderr with rich: a bar for a job with a known number of steps, and numbered step
lines for a pipeline. The library reports through plain callbacks; only the CLI draws."""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable, Iterator, Mapping


@contextlib.contextmanager
def bar(description: str, total: int, *, quiet: bool = False) -> Iterator[Callable[..., None]]:
    """Yield ``update(done, status="")`` drawing a bar of ``total`` steps (nothing when ``quiet``)."""
    if quiet:
        yield lambda done, status="": None
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    columns = (
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("{task.fields[status]}"),
    )
    # drawn from the first update on: a job refused before its first step prints its one line only
    with contextlib.ExitStack() as stack:
        drawn: list = []

        def update(done: int, status: str = "") -> None:
            if not drawn:
                p = stack.enter_context(Progress(*columns, console=Console(stderr=True), transient=False))
                drawn.extend((p, p.add_task(description, total=total, status="")))
            drawn[0].update(drawn[1], completed=done, status=status)

        yield update


@contextlib.contextmanager
def stages(labels: Mapping[str, str]) -> Iterator[Callable[[str, int, int], None]]:
    """Yield ``update(stage, done, total)`` drawing one bar per stage, labelled ``labels[stage]`` (the
    stage itself if not listed), on stderr only when it is a terminal; the bars vanish at the end."""
    from rich.console import Console
    from rich.progress import Progress

    console = Console(stderr=True)
    with Progress(console=console, transient=True, disable=not console.is_terminal) as p:
        tasks: dict[str, int] = {}

        def update(stage: str, done: int, total: int) -> None:
            if stage not in tasks:
                tasks[stage] = p.add_task(labels.get(stage, stage), total=total)
            p.update(tasks[stage], completed=done)

        yield update


class Steps:
    """Numbered progress lines on stderr, each with the time since the start."""

    def __init__(self) -> None:
        from rich.console import Console

        self.console = Console(stderr=True, highlight=False)
        self.n = 0
        self.start = time.perf_counter()

    def __call__(self, what: str) -> None:
        self.n += 1
        elapsed = time.perf_counter() - self.start
        self.console.print(f"[dim]{elapsed:6.1f} s[/dim]  [bold]{self.n:2d}[/bold]  {what}")
