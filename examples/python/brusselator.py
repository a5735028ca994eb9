#!/usr/bin/env python3
"""The Brusselator from SymPy to code, notebook-style, with the hopf Python package.

    x' = a - (b + 1) x + x^2 y,    y' = b x - x^2 y,    equilibrium (a, b/a)

1. the model made from SymPy expressions;
2. its exact Hopf conditions (Liu's): b = 1 + a^2 with omega^2 = a^2 (Strogatz, Nonlinear
   Dynamics and Chaos, example 8.3.2);
3. its Hopf points along b, with Kuznetsov's l1 (supercritical);
4. a stability map over (a, b), plotted with matplotlib when it is installed
   (``brusselator-map.png`` beside the working directory);
5. the generated code of its conditions.

Run from anywhere after ``pip install ./python``:  python examples/python/brusselator.py
"""

import sympy

import hopf

# 1. The model, from SymPy.
x, y, a, b = sympy.symbols("x y a b")
model = hopf.Model.from_sympy(
    states=[x, y],
    parameters=[a, b],
    equations=[a - (b + 1) * x + x**2 * y, b * x - x**2 * y],
    equilibrium=[a, b / a],
    values={a: 1},
    name="Brusselator",
)
print(model)

# 2. The exact conditions.
analysis = model.analysis()
print("charpoly:", analysis.charpoly)
print("Hopf where", analysis.hopf.zero, "= 0, with", analysis.hopf.positive, "> 0")
print("omega^2 =", analysis.hopf.omega_squared)
print("  solved for b:", sympy.solve(analysis.hopf.zero, b))

# 3. The Hopf points along b at a = 1, and at a = 2.
for a_value in (1.0, 2.0):
    for point in model.hopf_points("b", values={"a": a_value}, range=(0.0, 10.0)):
        print(f"  a = {a_value}: b = {point.value:.12g}, omega = {point.omega:.12g}, "
              f"l1 = {point.l1:.6g} ({point.kind}), equilibrium {point.equilibrium}")

# 4. The stability map over (a, b).
smap = model.map(x=("a", 0.2, 2.0, 91), y=("b", 0.2, 5.0, 97))
counts = {int(k): int((smap.unstable == k).sum()) for k in (0, 1, 2, hopf.UNDECIDED)}
print(f"map {smap}: points by unstable roots {counts}")
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("  (matplotlib is not installed: no plot)")
else:
    ax = smap.plot()
    ax.plot(smap.x, 1 + smap.x**2, "w--", label="b = 1 + a^2 (exact)")
    ax.legend(loc="upper left")
    ax.set_title("Brusselator: roots with positive real part")
    plt.savefig("brusselator-map.png", dpi=100)
    print("  wrote brusselator-map.png")

# 5. The generated code.
print(model.codegen("python", "hurwitz"))
