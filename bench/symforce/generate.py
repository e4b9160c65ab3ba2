"""SymForce 0.12's generated Rust for the base-frame geometric Jacobians of the two benchmarked
robots (the PUMA 560 with Craig's numbers and the Franka Panda to its flange), as a benchmark
peer for the `robot!`-generated `jacobian`.

Setup (once), and re-run from the repository root:

    python3 -m venv /tmp/sfvenv
    /tmp/sfvenv/bin/pip install symforce==0.12.0
    /tmp/sfvenv/bin/python bench/symforce/generate.py            # generate, then check
    /tmp/sfvenv/bin/python bench/symforce/generate.py --check    # only check the .rs files

SymForce runs `rustfmt` on what it generates when `rustfmt` is on PATH (the checked-in files
were formatted that way); without it the files are written unformatted (same code).

What is computed: J (6 x N) with rows [vx, vy, vz, wx, wy, wz] in the base frame, the velocity
of the tool frame's origin; column i = [z_i x (p_tool - p_i); z_i] with z_i, p_i joint i's
axis and origin in base coordinates (frame {i} of modified DH, Craig:
T_{i-1,i} = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(q_i) TransZ(d_i)); this is
`DhChain::jacobian` in runtime/src/chain.rs and the generated `jacobian` (README).

Formulations tried (all with SymForce's default symengine API and its default CSE; ops as
SymForce reports them in the generated header, `// Total ops: N`: every add, subtract,
multiply, divide and negation is one op, and so is every sin and every cos call):

    formulation                                   PUMA 560   Panda
    forward_cross      R_0i, p_0i as sf.Matrix33/V3,     122     204
                       column = z_i x (p_tool - p_i)
    forward_position_jacobian  linear rows from          105     364
                       p_tool.jacobian(q), angular z_i
    pose3_cross        sf.Pose3 / sf.Rot3 (quaternion)   262     358
                       chain, z_i from to_rotation_matrix
    pose3_position_jacobian  the same, linear rows from   534    1294
                       p_tool.jacobian(q)
    backward (kept)    r_i = p_tool - p_i in frame {i}     92     169
                       by an inward recursion,
                       column = [R_0i (e_z x r_i); R_0i e_z]

The script recomputes that table on every run (prints it) and generates the formulation with
the fewest ops for each robot. Also tried, not kept: symforce.set_symbolic_api("sympy") (its
CSE gives backward 115 / 172, forward_cross 107 / 202); homogeneous sf.Matrix44 products (same
counts as forward_*); z_i x (R_0i r_i) in base coordinates (106 / 229); p_tool - p_i summed
inward in base coordinates (173 / 252).

One extra file goes beyond SymForce itself: puma560_jacobian_sum_angles.rs is the kept PUMA
Jacobian after expanding every entry and applying sympy's sum-of-angles rule (fu's TR10i,
cos a cos b - sin a sin b -> cos(a + b)) before SymForce's codegen: 76 ops. The same pass makes
the Panda (no parallel axes) worse, 656 ops, so it has no such variant. sf.simplify (sympy's
simplify) did not finish on the PUMA in 15 minutes.

Check (runs after generation and asserts): at 100 random configurations, (1) SymForce's Python
backend generation of the same expressions and (2) the generated .rs files themselves,
translated line by line to Python, against an independent numpy implementation of the DH
formula above; all must agree to 1e-12.
"""

from __future__ import annotations

import math
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import symforce

symforce.set_symbolic_api("symengine")  # SymForce's default, stated to be explicit

import symforce.symbolic as sf  # noqa: E402
from symforce import codegen  # noqa: E402
from symforce.codegen import codegen_util  # noqa: E402
from symforce.codegen import PythonConfig  # noqa: E402
from symforce.codegen.backends.rust import RustConfig  # noqa: E402
from symforce.codegen.codegen_config import RenderTemplateConfig, ZeroEpsilonBehavior  # noqa: E402
from symforce.values import Values  # noqa: E402

HERE = Path(__file__).resolve().parent
TOL = 1e-12
CONFIGS = 100

# --------------------------------------------------------------------------------------------
# The robots: modified DH rows (alpha_{i-1} [deg], a_{i-1} [m], d_i [m]), theta_i = q_i, all
# revolute; the tool frame is TransZ(tool_d) from frame {N}.
# --------------------------------------------------------------------------------------------

ROBOTS = {
    # Craig's PUMA 560 (a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318); tool = frame {6}.
    "puma560": dict(
        links=[
            (0, 0.0, 0.0),
            (-90, 0.0, 0.0),
            (0, 0.4318, 0.15005),
            (-90, 0.0203, 0.4318),
            (90, 0.0, 0.0),
            (-90, 0.0, 0.0),
        ],
        tool_d=0.0,
    ),
    # Franka Panda, Franka's published Craig table (src/lib.rs `Panda`), to the flange
    # (`tool: (0, 0.107, 0, 0)`).
    "panda": dict(
        links=[
            (0, 0.0, 0.333),
            (-90, 0.0, 0.0),
            (90, 0.0, 0.316),
            (90, 0.0825, 0.0),
            (-90, -0.0825, 0.384),
            (90, 0.0, 0.0),
            (90, 0.088, 0.0),
        ],
        tool_d=0.107,
    ),
}

# --------------------------------------------------------------------------------------------
# Symbolic kinematics with SymForce's types
# --------------------------------------------------------------------------------------------


def sym_links(robot: str) -> list:
    """The DH rows as SymForce constants: angles exact multiples of sf.pi, lengths floats."""
    return [(sf.pi * sf.Integer(al) / 180, sf.S(a), sf.S(d)) for al, a, d in ROBOTS[robot]["links"]]


def rot_x(angle: sf.Scalar) -> sf.Matrix33:
    c, s = sf.cos(angle), sf.sin(angle)
    return sf.Matrix33([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_z(angle: sf.Scalar) -> sf.Matrix33:
    c, s = sf.cos(angle), sf.sin(angle)
    return sf.Matrix33([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def frames_matrix(links: list, q: list) -> list:
    """(R_0i, p_0i) of frames {1}..{N} as sf.Matrix33 / sf.V3."""
    R, p = sf.Matrix33.eye(), sf.V3()
    out = []
    for (alpha, a, d), qi in zip(links, q):
        Rx = rot_x(alpha)
        p = p + R * (Rx * sf.V3(a, 0, 0))
        R = R * Rx * rot_z(qi)
        p = p + R * sf.V3(0, 0, d)
        out.append((R, p))
    return out


def frames_pose3(links: list, q: list) -> list:
    """(R_0i, p_0i) from a chain of sf.Pose3 (sf.Rot3 is a quaternion)."""
    T = sf.Pose3.identity()
    out = []
    for (alpha, a, d), qi in zip(links, q):
        T = (
            T
            * sf.Pose3(R=sf.Rot3.from_angle_axis(alpha, sf.V3(1, 0, 0)), t=sf.V3(a, 0, 0))
            * sf.Pose3(R=sf.Rot3.from_angle_axis(qi, sf.V3(0, 0, 1)), t=sf.V3())
            * sf.Pose3(R=sf.Rot3.identity(), t=sf.V3(0, 0, d))
        )
        out.append((T.R.to_rotation_matrix(), T.t))
    return out


def assemble(linear: list, angular: list) -> sf.Matrix:
    n = len(linear)
    J = sf.Matrix(6, n)
    for i in range(n):
        for k in range(3):
            J[k, i] = linear[i][k]
            J[3 + k, i] = angular[i][k]
    return J


def cross_columns(frames: list, tool_d: sf.Scalar) -> sf.Matrix:
    R_n, p_n = frames[-1]
    p_tool = p_n + R_n * sf.V3(0, 0, tool_d)
    axes = [sf.V3(R[:, 2]) for R, _ in frames]
    return assemble([z.cross(p_tool - p) for z, (_, p) in zip(axes, frames)], axes)


def position_jacobian_columns(frames: list, tool_d: sf.Scalar, q: list) -> sf.Matrix:
    R_n, p_n = frames[-1]
    p_tool = p_n + R_n * sf.V3(0, 0, tool_d)
    Jv = p_tool.jacobian(sf.Matrix(q))
    return assemble([Jv[:, i] for i in range(len(q))], [R[:, 2] for R, _ in frames])


def backward_columns(links: list, tool_d: sf.Scalar, q: list) -> sf.Matrix:
    frames = frames_matrix(links, q)
    n = len(q)
    # r_i: the tool origin in frame {i}, r_{i-1} = T_{i-1,i} r_i.
    r = sf.V3(0, 0, tool_d)
    rs = [None] * n
    for i in range(n - 1, -1, -1):
        rs[i] = r
        if i > 0:
            alpha, a, d = links[i]
            r = rot_x(alpha) * (sf.V3(a, 0, 0) + rot_z(q[i]) * (sf.V3(0, 0, d) + r))
    e_z = sf.V3(0, 0, 1)
    return assemble(
        [R * e_z.cross(r_i) for (R, _), r_i in zip(frames, rs)], [R[:, 2] for R, _ in frames]
    )


FORMULATIONS = {
    "forward_cross": lambda L, t, q: cross_columns(frames_matrix(L, q), t),
    "forward_position_jacobian": lambda L, t, q: position_jacobian_columns(frames_matrix(L, q), t, q),
    "pose3_cross": lambda L, t, q: cross_columns(frames_pose3(L, q), t),
    "pose3_position_jacobian": lambda L, t, q: position_jacobian_columns(frames_pose3(L, q), t, q),
    "backward": backward_columns,
}

# Set by choose_formulations(): the formulation each robot's generated function uses.
CHOSEN: dict = {}


def robot_jacobian(robot: str, q: list) -> sf.Matrix:
    return FORMULATIONS[CHOSEN[robot]](sym_links(robot), sf.S(ROBOTS[robot]["tool_d"]), q)


def sum_angles(J: sf.Matrix) -> sf.Matrix:
    """sympy's fu rule TR10i on every expanded entry: products of sines and cosines that form
    cos(a +- b) or sin(a +- b) become that (not SymForce; see the module docstring)."""
    import sympy
    from sympy.simplify.fu import TR10i

    out = sf.Matrix(*J.shape)
    for r in range(J.shape[0]):
        for c in range(J.shape[1]):
            out[r, c] = sf.S(TR10i(sympy.expand(sympy.S(J[r, c]))))
    return out


# The functions SymForce generates from. Their docstrings become the Rust doc comments.


def puma560_jacobian(
    q1: sf.Scalar, q2: sf.Scalar, q3: sf.Scalar, q4: sf.Scalar, q5: sf.Scalar, q6: sf.Scalar
) -> sf.Matrix66:
    """
    PUMA 560 (Craig's modified DH table) geometric Jacobian in the base frame, rows
    [vx, vy, vz, wx, wy, wz], of the origin of frame {6}, at joint angles q1..q6 [rad].
    Generated by bench/symforce/generate.py.
    """
    return sf.Matrix66(robot_jacobian("puma560", [q1, q2, q3, q4, q5, q6]))


def puma560_jacobian_sum_angles(
    q1: sf.Scalar, q2: sf.Scalar, q3: sf.Scalar, q4: sf.Scalar, q5: sf.Scalar, q6: sf.Scalar
) -> sf.Matrix66:
    """
    puma560_jacobian after sympy's sum-of-angles rewrite (fu TR10i) of every expanded entry:
    the same Jacobian, not SymForce alone. Generated by bench/symforce/generate.py.
    """
    return sf.Matrix66(sum_angles(robot_jacobian("puma560", [q1, q2, q3, q4, q5, q6])))


def panda_jacobian(
    q1: sf.Scalar,
    q2: sf.Scalar,
    q3: sf.Scalar,
    q4: sf.Scalar,
    q5: sf.Scalar,
    q6: sf.Scalar,
    q7: sf.Scalar,
) -> sf.Matrix67:
    """
    Franka Panda (Franka's modified DH table) geometric Jacobian in the base frame, rows
    [vx, vy, vz, wx, wy, wz], of the flange (frame {7} moved 0.107 m along its z), at joint
    angles q1..q7 [rad]. Generated by bench/symforce/generate.py.
    """
    return sf.Matrix67(robot_jacobian("panda", [q1, q2, q3, q4, q5, q6, q7]))


# (function, robot, N)
FUNCTIONS = [
    (puma560_jacobian, "puma560", 6),
    (puma560_jacobian_sum_angles, "puma560", 6),
    (panda_jacobian, "panda", 7),
]

# --------------------------------------------------------------------------------------------
# Code generation
# --------------------------------------------------------------------------------------------


def rust_config() -> RustConfig:
    # No expression here uses epsilon; ALLOW only silences SymForce's warning about it being 0.
    cfg = RustConfig(zero_epsilon_behavior=ZeroEpsilonBehavior.ALLOW)
    if shutil.which("rustfmt") is None:
        print("warning: rustfmt not on PATH, writing unformatted Rust", file=sys.stderr)
        cfg.render_template_config = RenderTemplateConfig(autoformat=False)
    return cfg


def op_count(J: sf.Matrix, n: int) -> int:
    q = [sf.Symbol(f"q{i + 1}") for i in range(n)]
    cg = codegen.Codegen(
        inputs=Values(**{str(s): s for s in q}),
        outputs=Values(jacobian=J),
        config=rust_config(),
        name="jacobian",
    )
    return cg.total_ops()


def choose_formulations() -> None:
    print(f"{'formulation':28}" + "".join(f"{r:>10}" for r in ROBOTS))
    counts = {r: {} for r in ROBOTS}
    for name, form in FORMULATIONS.items():
        row = f"{name:28}"
        for robot, spec in ROBOTS.items():
            n = len(spec["links"])
            q = [sf.Symbol(f"q{i + 1}") for i in range(n)]
            J = form(sym_links(robot), sf.S(spec["tool_d"]), q)
            counts[robot][name] = op_count(J, n)
            row += f"{counts[robot][name]:>10}"
        print(row, flush=True)
    for robot in ROBOTS:
        CHOSEN[robot] = min(counts[robot], key=counts[robot].get)
        print(f"{robot}: keeping {CHOSEN[robot]} ({counts[robot][CHOSEN[robot]]} ops)")


def op_breakdown(J: sf.Matrix) -> str:
    """The op count by kind, as SymForce counts it (its CSE, then its count_ops)."""
    import sympy
    from symforce import _sympy_count_ops

    temps, outs = codegen_util.perform_cse(
        codegen_util.DenseAndSparseOutputTerms(dense=[J.to_storage()], sparse=[])
    )
    exprs = [sympy.S(e) for _, e in temps] + [sympy.S(e) for e in outs.dense[0]]
    return str(_sympy_count_ops.count_ops(exprs, visual=True))


def generate() -> None:
    for func, robot, n in FUNCTIONS:
        cg = codegen.Codegen.function(
            func=func,
            config=rust_config(),
            # A named output, not the return value: the Rust template returns a matrix as
            # `SVector::<f64, 36>::new(..36 args..)`, which nalgebra has no constructor for.
            output_names=["jacobian"],
        )
        # SymForce writes rust/symforce/sym/<name>.rs under output_dir unless told to skip the
        # nesting; generate into a scratch directory and keep only the .rs file.
        with tempfile.TemporaryDirectory() as tmp:
            paths = cg.generate_function(output_dir=tmp, skip_directory_nesting=True)
            (rs,) = [p for p in paths.generated_files if p.suffix == ".rs"]
            shutil.copyfile(rs, HERE / f"{func.__name__}.rs")
        J = func(*[sf.Symbol(f"q{i + 1}") for i in range(n)])
        print(f"wrote bench/symforce/{func.__name__}.rs ({cg.total_ops()} ops: {op_breakdown(J)})")


# --------------------------------------------------------------------------------------------
# Check
# --------------------------------------------------------------------------------------------


def numpy_kinematics(robot: str, q: np.ndarray):
    """Independent reference: 4x4 products of the modified DH transforms. Returns the frames
    {1}..{N} (4x4, base coordinates) and the tool origin."""
    spec = ROBOTS[robot]

    def rx(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])

    def rz(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])

    def trans(x, y, z):
        m = np.eye(4)
        m[:3, 3] = (x, y, z)
        return m

    T = np.eye(4)
    frames = []
    for (alpha_deg, a, d), qi in zip(spec["links"], q):
        T = T @ rx(math.radians(alpha_deg)) @ trans(a, 0, 0) @ rz(qi) @ trans(0, 0, d)
        frames.append(T.copy())
    tip = (T @ trans(0, 0, spec["tool_d"]))[:3, 3]
    return frames, tip


def numpy_jacobian(robot: str, q: np.ndarray) -> np.ndarray:
    frames, tip = numpy_kinematics(robot, q)
    J = np.zeros((6, len(q)))
    for i, F in enumerate(frames):
        z, p = F[:3, 2], F[:3, 3]
        J[:3, i] = np.cross(z, tip - p)
        J[3:, i] = z
    return J


def python_backend(func, n: int):
    """SymForce's Python-backend generation of the same function (returns the matrix)."""
    cg = codegen.Codegen.function(
        func=func,
        config=PythonConfig(zero_epsilon_behavior=ZeroEpsilonBehavior.ALLOW),
        output_names=["jacobian"],
        return_key="jacobian",
    )
    tmp = tempfile.mkdtemp(prefix="sf_check_")
    paths = cg.generate_function(output_dir=tmp, namespace="sf_check")
    f = codegen_util.load_generated_function(func.__name__, paths.function_dir)
    shutil.rmtree(tmp)
    return f


def rust_as_python(path: Path, n: int):
    """The generated .rs body translated statement by statement into a Python function."""
    src = path.read_text()
    body = src[src.index("// Intermediate terms") :]
    body = "\n".join(line for line in body.splitlines() if not line.strip().startswith("//"))

    def expr(e: str) -> str:
        e = " ".join(e.split())
        e = re.sub(r"\b(\d+(?:\.\d+)?(?:e[-+]?\d+)?)_f64\b", r"\1", e)
        e = e.replace("core::f64::consts::PI", "math.pi")
        recv = r"(\b\w+|\([^()]*\))"
        while True:
            e2 = re.sub(recv + r"\.(sin|cos)\(\)", r"math.\2(\1)", e)
            e2 = re.sub(recv + r"\.powi\((-?\d+)\)", r"(\1**\2)", e2)
            if e2 == e:
                break
            e = e2
        leftover = re.sub(r"math\.(sin|cos|pi)|_tmp\d+|\bq\d\b|[-+*/() .0-9e]", "", e)
        assert leftover == "", f"{path.name}: cannot translate {e!r} (left {leftover!r})"
        return e

    lines = [f"def f({', '.join(f'q{i + 1}' for i in range(n))}):", f"    J = np.zeros((6, {n}))"]
    stmt = re.compile(r"let (_tmp\d+): f64 =(.*?);|jacobian\[\((\d), (\d)\)\] =(.*?);", re.S)
    outputs = set()
    for m in stmt.finditer(body):
        if m.group(1):
            lines.append(f"    {m.group(1)} = {expr(m.group(2))}")
        else:
            outputs.add((int(m.group(3)), int(m.group(4))))
            lines.append(f"    J[{m.group(3)}, {m.group(4)}] = {expr(m.group(5))}")
    assert outputs == {(r, c) for r in range(6) for c in range(n)}, f"{path.name}: missing entries"
    lines.append("    return J")
    scope = {"math": math, "np": np}
    exec("\n".join(lines), scope)
    return scope["f"]


def check() -> None:
    # The numpy reference against known poses at q = 0 (Craig's PUMA: (a2 + a3, d3, -d4); the
    # Panda's flange: (0.088, 0, 0.333 + 0.316 + 0.384 - 0.107)).
    assert np.allclose(numpy_kinematics("puma560", np.zeros(6))[1], [0.4521, 0.15005, -0.4318])
    assert np.allclose(numpy_kinematics("panda", np.zeros(7))[1], [0.088, 0.0, 0.926])

    rng = np.random.default_rng(20240512)
    worst_all = 0.0
    for func, robot, n in FUNCTIONS:
        py = python_backend(func, n)
        rs = rust_as_python(HERE / f"{func.__name__}.rs", n)
        worst = {"python backend": 0.0, "generated .rs": 0.0}
        for _ in range(CONFIGS):
            q = rng.uniform(-math.pi, math.pi, n)
            ref = numpy_jacobian(robot, q)
            worst["python backend"] = max(worst["python backend"], np.abs(np.asarray(py(*q)) - ref).max())
            worst["generated .rs"] = max(worst["generated .rs"], np.abs(rs(*q) - ref).max())
        print(
            f"{func.__name__}: max |entry - numpy| over {CONFIGS} configurations: "
            + ", ".join(f"{k} {v:.2e}" for k, v in worst.items())
        )
        for k, v in worst.items():
            assert v <= TOL, f"{func.__name__}: {k} disagrees with numpy by {v:.3e}"
        worst_all = max(worst_all, *worst.values())
    print(f"check passed: worst error {worst_all:.2e} <= {TOL:g}")


def main() -> None:
    t0 = time.time()
    choose_formulations()  # also what the Python-backend check generates from
    if "--check" not in sys.argv[1:]:
        generate()
    check()
    print(f"done in {time.time() - t0:.1f} s")


if __name__ == "__main__":
    main()
