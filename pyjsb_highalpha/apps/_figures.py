"""What the ``function``-kind reproduce figures share (private to :mod:`pyjsb_highalpha.apps`).

Every ``function`` figure of :mod:`pyjsb_highalpha.apps.reproduce` (the bifurcation, basin,
asymmetry and rig/flight figure modules of this layer) is called as
``func(spec, out_dir, *, runner, progress, root, echo)`` (figures that run a batch, the
basin maps, also take ``executor=None``, which ``run_figure`` passes only to functions with
that keyword), returns a
:class:`~pyjsb_highalpha.apps.reproduce.FigureOutput` and ends by writing its caption file
``<id>.md``.  :func:`figure_doc` writes the numpydoc of that calling convention into a
figure's docstring, :func:`finish` prints the caption and writes the caption file.
"""
from __future__ import annotations

__all__ = ["PARAMETERS_MARK", "figure_doc", "finish"]

#: the docstring line that :func:`figure_doc` replaces by the ``Parameters`` header and six entries
PARAMETERS_MARK = "%(figure_parameters)s"

_PARAMETERS = """Parameters
----------
spec : pyjsb_highalpha.apps.reproduce.FigureSpec
    The registry entry (id, title).
out_dir : pathlib.Path
    Output folder.
runner : callable, optional
    {runner}
progress : file or None
    {progress}
root : path-like, optional
    JSBSim root.
echo : file, optional
    {echo}"""

_RETURNS = """Returns
-------
pyjsb_highalpha.apps.reproduce.FigureOutput
    The images, caption, CSV files, figures and measured metrics."""


def figure_doc(*, runner: str = "Unused.", progress: str = "Unused.", echo: str = "Where to print the caption."):
    """Decorator: document a figure function's ``spec, out_dir, runner, progress, root, echo`` and return.

    The line :data:`PARAMETERS_MARK` of the function's docstring (where its ``Parameters``
    section starts, indented like the section headers) becomes the section header and the
    six entries; entries of further parameters may follow it.  The ``Returns`` section is
    appended.

    Parameters
    ----------
    runner, progress, echo : str
        What the function does with these arguments (one sentence each).

    Returns
    -------
    callable
        ``decorate(func) -> func`` (its ``__doc__`` completed).

    Examples
    --------
    >>> @figure_doc(runner="Unused (no flight).")
    ... def fig(spec, out_dir, *, runner=None, progress=None, root=None, echo=None):
    ...     '''A figure.
    ...
    ...     %(figure_parameters)s
    ...     '''
    >>> [line.strip() for line in fig.__doc__.splitlines()[8:10]]
    ['runner : callable, optional', 'Unused (no flight).']
    >>> fig.__doc__.splitlines()[-3:-1]
    ['    -------', '    pyjsb_highalpha.apps.reproduce.FigureOutput']
    """
    block = _PARAMETERS.format(runner=runner, progress=progress, echo=echo).splitlines()
    returns = [""] + _RETURNS.splitlines()

    def decorate(func):
        if func.__doc__ is None:                    # python -OO
            return func
        lines = func.__doc__.splitlines()
        i = next(k for k, line in enumerate(lines) if line.strip() == PARAMETERS_MARK)
        indent = lines[i][:len(lines[i]) - len(lines[i].lstrip())]
        lines[i:i + 1] = [indent + line for line in block]
        while not lines[-1].strip():
            lines.pop()
        func.__doc__ = "\n".join(lines + [indent + line if line else "" for line in returns]) + "\n"
        return func

    return decorate


def finish(spec, out_dir, images, caption: str, *, csv_files=(), figures=(), metrics=None, details: str = "",
           echo=None):
    """Print ``caption`` to ``echo`` (when given), write ``<id>.md`` and return the figure's output.

    Parameters
    ----------
    spec : pyjsb_highalpha.apps.reproduce.FigureSpec
        The figure (id, title).
    out_dir : path-like
        Output folder (exists).
    images : pathlib.Path or sequence of pathlib.Path
        The image(s), main one first.
    caption : str
        The caption text.
    csv_files : sequence of pathlib.Path, optional
        Tables written.
    figures : sequence of matplotlib.figure.Figure, optional
        The figures drawn, in the order of the images.
    metrics : mapping, optional
        Measured values the caption quotes.
    details : str, optional
        Markdown after the caption (trailing newlines are dropped).
    echo : file, optional
        Where to print the caption.

    Returns
    -------
    pyjsb_highalpha.apps.reproduce.FigureOutput
        From :func:`pyjsb_highalpha.apps.reproduce.write_function_figure`.
    """
    from pyjsb_highalpha.apps.reproduce import write_function_figure

    if echo is not None:
        print(caption, file=echo)
    return write_function_figure(spec, out_dir, images, caption, details=details.rstrip("\n"), csv_files=csv_files,
                                 figures=figures, metrics=metrics)
