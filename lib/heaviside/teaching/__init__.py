"""heaviside.teaching: everything the notebooks need beyond the maths.

The maths modules of :mod:`heaviside` import nothing of matplotlib or ipywidgets; this
subpackage holds the presentation, built on them.

plots
    Figure style, the fixed colours of modes and variables, named artists (found by gid).
widgets, webplot
    The interactive-panel machinery (sliders, readouts, live figures drawn in the page).
compat
    The workarounds that touch ipympl's and matplotlib's private API (for figures that stay on ipympl).
panels
    The lessons' panels, one module per topic; each topic's ``draw_*`` functions draw its figures
    of the report (figs. 1, 2, 3, 6 ...) for the static cells and for the live panel alike.
reference
    The independent check of a lesson's curve against scipy's ``solve_ivp`` (in a forked child).
kernel_memory
    A lesson's kernel returns the memory its cells freed to the operating system.
tables
    Deterministic Markdown tables of the data and of the audit of Example I.
exercises
    The exercises' self-checks: texts in ``lessonNN.yaml``, answers computed in ``lessonNN.py``.
guide
    The instructor's guide's worked answers.
"""
