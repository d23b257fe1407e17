#!/usr/bin/env python3
"""The Python peers of `cloud-analytics bench`, on the same exported data and settings.

Drive faults (the bench's CSV: features, `split` and `label`): the bench's own split (by
episode; without a `split` column a stratified 70/15/15 draw of its own), z-score limited
to 3 sigma; scikit-learn SVC (RBF, C 10,
gamma 'scale') on the whole training set and on a 1200-row subsample, RandomForestClassifier
(100 trees, depth <= 10), MLPClassifier (6 logistic hidden nodes, SGD lr 0.05, batch 32,
early stopping); pygad with GA-BP's GA (population 50, 300 generations, crossover 0.9,
mutation 0.1, chromosome = hidden count 4-15 + the weights of the largest network, fitness
1/(E + delta) on 600 training rows), GA only.
Gripper current (the `dataset export gripper` CSV): MLPRegressor (10 ReLU, Adam lr 0.01, 500
epochs) and pyswarms (50 particles, 200 iterations, c1 1.5, c2 1.7, inertia 0.9 -> 0.4) over
the 2-10-1 network's weights, PSO only.

Prints one JSON document: {"peers": {"<name>": {"train_s": .., "infer_us": .., ...}}}.
"""
import argparse
import json
import time

import numpy as np


def stratified(y, fractions, rng):
    parts = [[] for _ in fractions]
    for c in np.unique(y):
        idx = np.flatnonzero(y == c)
        rng.shuffle(idx)
        start = 0
        for k, f in enumerate(fractions):
            n = int(round(len(idx) * f)) if k < len(fractions) - 1 else len(idx) - start
            parts[k].extend(idx[start:start + n])
            start += n
    return [np.array(sorted(p)) for p in parts]


def timed(f):
    t0 = time.perf_counter()
    r = f()
    return r, time.perf_counter() - t0


def drive(path, seed, out):
    from sklearn.ensemble import RandomForestClassifier
    from sklearn.neural_network import MLPClassifier
    from sklearn.svm import SVC
    import pygad

    data = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
    names = [n for n in data.dtype.names if n not in ("label", "split")]
    x = np.column_stack([data[n].astype(float) for n in names])
    y = np.array([int(str(v)[1:]) for v in data["label"]])
    rng = np.random.default_rng(seed)
    if "split" in data.dtype.names:
        # The bench's own split (by episode), so both sides use the same windows.
        part = np.array([str(v) for v in data["split"]])
        train, val, test = (np.flatnonzero(part == p) for p in ("train", "val", "test"))
    else:
        train, val, test = stratified(y, [0.70, 0.15, 0.15], rng)
    mean, sd = x[train].mean(0), x[train].std(0) + 1e-12
    z = np.clip((x - mean) / sd, -3, 3)
    xt, yt, xs, ys = z[train], y[train], z[test], y[test]
    acc = lambda p: float((p == ys).mean())

    def fit_eval(name, model, xtrain, ytrain):
        _, t = timed(lambda: model.fit(xtrain, ytrain))
        p, ti = timed(lambda: model.predict(xs))
        out[name] = {"train_s": t, "infer_us": ti * 1e6 / len(xs), "accuracy": acc(p), "rows": int(len(xtrain))}

    sub = stratified(yt, [1200 / len(yt), 1 - 1200 / len(yt)], rng)[0]
    fit_eval("sklearn_svc_1200", SVC(C=10, gamma="scale"), xt[sub], yt[sub])
    fit_eval("sklearn_svc", SVC(C=10, gamma="scale"), xt, yt)
    fit_eval("sklearn_random_forest", RandomForestClassifier(n_estimators=100, max_depth=10, random_state=seed, n_jobs=2), xt, yt)
    fit_eval("sklearn_mlp_classifier", MLPClassifier(hidden_layer_sizes=(6,), activation="logistic", solver="sgd",
             learning_rate_init=0.05, batch_size=32, max_iter=150, early_stopping=True, n_iter_no_change=12,
             validation_fraction=0.15, random_state=seed), xt, yt)

    # pygad: GA-BP's GA only, same population / generations / operators, numpy fitness.
    fit_rows = stratified(yt, [600 / len(yt), 1 - 600 / len(yt)], rng)[0]
    fx, fy = xt[fit_rows], np.eye(6)[yt[fit_rows]]
    nf, hmax, k = xt.shape[1], 15, 6
    n_genes = hmax * nf + hmax + k * hmax + k
    g1, g2 = 3.0 / np.sqrt(nf), 3.0

    def fitness(ga, sol, idx):
        h = int(sol[0])
        w = sol[1:]
        w1 = w[: hmax * nf].reshape(hmax, nf)[:h] * g1
        b1 = w[hmax * nf: hmax * nf + hmax][:h] * g1
        o = hmax * nf + hmax
        w2 = w[o: o + k * hmax].reshape(k, hmax)[:, :h] * (g2 / np.sqrt(h))
        b2 = w[o + k * hmax:] * (g2 / np.sqrt(h))
        hid = 1 / (1 + np.exp(-(fx @ w1.T + b1)))
        a = hid @ w2.T + b2
        a = np.exp(a - a.max(1, keepdims=True))
        p = a / a.sum(1, keepdims=True)
        e = 0.5 * ((p - fy) ** 2).sum(1).mean()
        return 1.0 / (e + 1e-3)

    gene_space = [range(4, 16)] + [{"low": -1.0, "high": 1.0}] * n_genes
    ga = pygad.GA(num_generations=300, num_parents_mating=25, fitness_func=fitness, sol_per_pop=50,
                  num_genes=n_genes + 1, gene_space=gene_space, crossover_type="single_point",
                  crossover_probability=0.9, mutation_type="random", mutation_probability=0.1,
                  keep_elitism=2, random_seed=seed, suppress_warnings=True)
    _, t = timed(ga.run)
    sol, fit, _ = ga.best_solution()
    out["pygad_ga"] = {"train_s": t, "best_fitness": float(fit), "hidden": int(sol[0]),
                       "evaluations": 50 * 301}


def gripper(path, seed, out):
    from sklearn.neural_network import MLPRegressor
    import pyswarms as ps

    d = np.genfromtxt(path, delimiter=",", names=True)
    x = np.column_stack([d["diameter_mm"], d["opening_pct"]])
    y = d["label"]
    lo, hi = x.min(0), x.max(0)
    xs = (x - lo) / (hi - lo)
    ys = (y - y.min()) / (y.max() - y.min())
    m = MLPRegressor(hidden_layer_sizes=(10,), activation="relu", solver="adam", learning_rate_init=0.01,
                     max_iter=500, batch_size=len(xs), random_state=seed, tol=0, n_iter_no_change=10**9)
    _, t = timed(lambda: m.fit(xs, ys))
    p, ti = timed(lambda: m.predict(xs))
    out["sklearn_mlp_regressor"] = {"train_s": t, "infer_us": ti * 1e6 / len(xs),
                                    "r2_train": float(1 - ((p - ys) ** 2).sum() / ((ys - ys.mean()) ** 2).sum())}

    def cost(pos):
        w1 = pos[:, :20].reshape(-1, 10, 2)
        b1 = pos[:, 20:30]
        w2 = pos[:, 30:40]
        b2 = pos[:, 40]
        h = np.maximum(0, np.einsum("pjk,nk->pnj", w1, xs) + b1[:, None, :])
        o = np.einsum("pnj,pj->pn", h, w2) + b2[:, None]
        return ((o - ys[None, :]) ** 2).mean(1)

    opt = ps.single.GlobalBestPSO(n_particles=50, dimensions=41, options={"c1": 1.5, "c2": 1.7, "w": 0.9},
                                  bounds=(-np.ones(41), np.ones(41)), oh_strategy={"w": "lin_variation"})
    np.random.seed(seed)
    (best, _), t = timed(lambda: opt.optimize(cost, iters=200, verbose=False))
    out["pyswarms_pso"] = {"train_s": t, "best_mse": float(best), "evaluations": 50 * 200}


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--drive", required=True)
    a.add_argument("--gripper", required=True)
    a.add_argument("--seed", type=int, default=1)
    args = a.parse_args()
    out = {}
    gripper(args.gripper, args.seed, out)
    drive(args.drive, args.seed, out)
    import sklearn, pygad, pyswarms
    print(json.dumps({"peers": out, "versions": {"numpy": np.__version__, "scikit-learn": sklearn.__version__,
                                                 "pygad": pygad.__version__, "pyswarms": pyswarms.__version__}}))


if __name__ == "__main__":
    main()
