"""The command line starts without loading solvers it does not use (issue 21): what a
command imports is checked here, how long it takes is measured in bench/bench_cli.py."""

import json
import subprocess
import sys

import pytest

HEAVY = ("numba", "pyomo", "highspy", "scipy", "networkx", "matplotlib", "dask", "distributed")


def _loaded_after(code: str) -> set[str]:
    """The heavy top-level packages in sys.modules after running ``code`` in a fresh interpreter."""
    probe = f"{code}\nimport json, sys\nprint(json.dumps(sorted({{m.split('.')[0] for m in sys.modules}})))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout
    return set(json.loads(out.splitlines()[-1])) & set(HEAVY)


@pytest.mark.parametrize(
    "argv", [["--help"], ["worst-case", "--help"], ["worst-case", "--model", "XX", "--alpha", "0"], ["--version"]]
)
def test_help_and_bad_arguments_load_no_solver(argv):
    code = (
        f"import contextlib, io\nfrom solvers.cli import main\nwith contextlib.redirect_stdout(io.StringIO()), "
        f"contextlib.redirect_stderr(io.StringIO()):\n    main({argv!r})"
    )
    assert _loaded_after(code) == set()


def test_import_solvers_loads_no_solver():
    assert _loaded_after("import solvers") == set()


def test_a_finite_ring_query_loads_only_highs():
    """The finite ring ILP goes to HiGHS as rows: no Pyomo, numba, scipy or networkx."""
    code = (
        "from solvers.cli import main\nmain(['worst-case', '--model', 'SI', '--alpha', '3/10', '--n', '10', "
        "'--gamma', '1/2', '--json'])"
    )
    assert _loaded_after(code) == {"highspy"}


def test_lazy_names_resolve_to_the_same_objects():
    import solvers
    from solvers.api import worst_case
    from solvers.graph.protect.api import protect

    assert solvers.worst_case is worst_case and solvers.protect is protect
    assert set(solvers.__all__) <= set(dir(solvers))
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        solvers.nothing  # noqa: B018
