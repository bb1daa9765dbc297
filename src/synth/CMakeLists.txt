# synth: filled in by its owner.
