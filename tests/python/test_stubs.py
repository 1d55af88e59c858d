"""The type stubs describe the module: every public name has a stub and every stub a name."""

import ast
import os

import liftdyn


def stub_names(module):
    path = os.path.join(os.path.dirname(module.__file__), os.path.basename(module.__file__).replace(".py", ".pyi"))
    tree = ast.parse(open(path).read())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets)
        elif isinstance(node, ast.ImportFrom) and node.module is None:
            names.update(a.asname or a.name for a in node.names)
    return names


def public_names(module):
    return {n for n in dir(module) if not n.startswith("_") and not isinstance(getattr(module, n), type(os))
            or n == "crane"}


def test_every_public_name_has_a_stub():
    for module, aliases in [(liftdyn, {"_Model", "_Integrator", "_FloatArray", "_ComplexArray", "_Designs",
                                        "_Progress", "_Spec"}),
                            (liftdyn.crane, {"_Task", "_Method", "_FloatArray", "_Path"})]:
        stubs = stub_names(module) - aliases - {"Any", "Callable", "Dict", "List", "Literal", "Mapping", "Optional",
                                                "Sequence", "Tuple", "Union", "overload", "np", "npt", "os",
                                                "__version__"}
        public = public_names(module) - {"annotations"}
        assert public - stubs == set(), f"{module.__name__}: no stub"
        assert stubs - public == set(), f"{module.__name__}: stub without a name"


def test_docstrings_carry_units_and_equations():
    assert "Eq. (14)" in liftdyn.state_matrix.__doc__
    assert "[m]" in liftdyn.a_cr_static.__doc__ and "det S(a)" in liftdyn.a_cr_static.__doc__
    assert "Eq. (32)" in liftdyn.rope_stiffness_eq32.__doc__
    assert "Eq. (16)" in liftdyn.crane.Pendulum.omega.__doc__
