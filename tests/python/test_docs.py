"""The module documents itself: every public name and member has a docstring beyond its
signature, and help(braver.walk_loop) lists exactly the options it takes, with their defaults."""
import ast
import re

import braver


def described(doc):
    """The docstring without pybind11's signature lines."""
    lines = [l for l in (doc or "").splitlines() if l.strip() and not re.match(r"^\s*(\d+\. )?[\w.]+\(.*\)( -> .*)?$", l)]
    return "\n".join(lines).strip()


def test_every_public_name_and_member_has_a_docstring():
    missing = []
    for name in braver.__all__:
        obj = getattr(braver, name)
        if not described(obj.__doc__):
            missing.append(name)
        if isinstance(obj, type):
            for attr, member in vars(obj).items():
                if attr.startswith("__") or attr.startswith("_pybind11"):
                    continue
                if not described(getattr(member, "__doc__", None)):
                    missing.append(name + "." + attr)
    assert missing == []


def test_walk_loop_help_lists_its_options_with_their_defaults():
    doc = braver.walk_loop.__doc__
    options = dict(re.findall(r"^    (\w+)=(\S+)", doc, re.M))
    assert {"speed", "disturbances", "observers", "compensation", "seed", "extend"} <= set(options)
    defaults = {k: ast.literal_eval(v) for k, v in options.items()}
    # Every documented option is accepted with its documented default, and gives the default loop.
    loop = braver.walk_loop(**defaults)
    assert loop.observer_names == ["proposed"]
    assert braver.walk_loop().diagram.to_dot() == loop.diagram.to_dot()
    assert braver.run_walk.__doc__.count("=") >= len(options)
