"""The simulation engine behind both doors (``simulate(n=...)`` on a ring and
``simulate(graph=...)``): log-linear learning under a placement on any graph.

- :mod:`.rng`: xoshiro256**, an exactly uniform agent index, exact Bernoulli tails, popcount.
- :mod:`.tables`: switching probabilities per (degree, x-neighbours, adversary) class.
- :mod:`.scalar`: one chain, every revision simulated (β ≈ 1).
- :mod:`.packed`: up to 64 chains ("lanes") bit-packed in one word per agent, every revision.
- :mod:`.jump`, :mod:`.weighted`, :mod:`.tree`: the jump chain (idle steps skipped exactly).
- :mod:`.placed`, :mod:`.placements`: the jump chain re-placing a state-dependent policy
  (DI, DU) after every flip, and the compiled placements the stability checks share.
- :mod:`.run`: replicas, chunks, the kernel choice and the result.
"""
