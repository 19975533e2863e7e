"""The Evaluation Prediction Module (the paper's EPM and Algorithm 2), checked against true counterfactuals.

* :mod:`.truth` - true counterfactual rollouts recorded during training (forked simulation);
* :mod:`.config` - frozen configs of the predictive model, the crash classifier and the evaluation;
* :mod:`.data` - transitions of stores as clean 4-frame stacks, split by episode;
* :mod:`.models` - predictive model O(s, a) -> (s', r), crash classifier C(s, s'), SSIM loss, metrics;
* :mod:`.fit` - training loops and the paper's EPM table metrics;
* :mod:`.counterfactual` - Algorithm 2 inside the learned models, and the comparison with the truth;
* :mod:`.report` - Markdown / JSON report and the disagreement gallery;
* ``python -m iddqn_sumo.epm collect | train | evaluate`` - the command line.

See ``docs/epm.md`` for how to use it and ``docs/paper-fidelity.md`` for the departures from the paper.
"""
