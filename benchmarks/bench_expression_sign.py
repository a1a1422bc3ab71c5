"""expression_sign: one-shot elimination times against the cost model
(exactgrasp.numbers.real.elimination_cost).  Run from the repository root:
``PYTHONPATH=$PWD python benchmarks/bench_expression_sign.py``."""
import random
import time
from fractions import Fraction

import flint

from exactgrasp.algebra import poly as P
from exactgrasp.numbers import Real
from exactgrasp.numbers.real import _eliminant, elimination_cost


def _number(d, seed, h):
    rnd = random.Random(seed)
    while True:
        f = flint.fmpz_poly([rnd.randint(-h, h) for _ in range(d)] + [1])
        if f.degree() == d and len(P.irreducible_factors(f)) == 1:
            rs = Real.roots(f)
            if rs:
                return rs[0]


def main():
    fn = lambda a, b, c, d: a * d - b * c + a * b  # noqa: E731
    print(f"{'degrees':>16} {'height':>7} {'cost':>10} {'eliminant s':>12}")
    for degs, h in [((4, 4, 2, 2), 9), ((3, 3, 3, 3), 9), ((8, 6, 2, 1), 9), ((4, 4, 4, 4), 9),
                    ((6, 6, 6, 1), 9), ((10, 10, 1, 1), 10 ** 6), ((16, 16, 1, 1), 10 ** 20), ((60, 4, 1, 1), 10 ** 40)]:
        args = [_number(d, i, h) if d > 1 else Real(Fraction(i + 2, 3)) for i, d in enumerate(degs)]
        t = time.perf_counter()
        _eliminant(fn, args, None)
        print(f"{str(degs):>16} {h:>7.0e} {elimination_cost(args):>10.2e} {time.perf_counter() - t:>12.3f}")


if __name__ == "__main__":
    main()
