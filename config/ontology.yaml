# monocle ontology: which obstacle-detection agents run, how much the arbiter
# trusts each, how often they run, and how the host behaves.
#
# Every key is checked when monocle starts: a misspelt key, a value of the
# wrong type or out of range, or an agent no plugin provides stops the start
# with file:line:column and the valid choices. Nothing is ignored silently.
# Run `monocle check` to validate an edited file without opening a camera.
# Every key is described in docs/ontology.md.

version: 1  # format of this file; must be 1

# How the host runs the agents. Every key is optional; the values below are
# the defaults.
host:
  # Where agent plugins are looked for. Left out, the host uses its own plugin
  # folder (../lib/monocle/plugins next to the monocle executable). A relative
  # path is relative to this file's folder, not to the working directory.
  # plugin_path: ../build/lib/monocle/plugins

  # adaptive: each agent runs its full estimation every min..max frames,
  #   more often when it is confident in the scene (the paper's behaviour).
  # all-threads: every enabled agent runs on every frame, each in its own thread.
  # sequential: every enabled agent runs on every frame, one after another on
  #   one thread (the reference the others are checked against).
  schedule: adaptive

  # How one answer is chosen (docs/calibration.md):
  #   most_confident: the agent whose confidence x weight is highest wins
  #     (the paper's policy; needs no calibration);
  #   calibrated: the answer most likely right by the calibration wins;
  #   fused: the agents' calibrated obstacle probabilities are combined in
  #     weighted log-odds, so agents that agree can outvote one that is wrong.
  # fused is the default: chosen when it scored best on clips the calibration
  # was not fitted on. With today's calibration it trails most_confident by
  # 0.003 F1 over the whole report set and by 0.004 on the generated report
  # split (docs/results.md); the choice is not re-made on the report side.
  arbiter: fused

  # What each agent's confidence means, measured: written by
  #   build/bin/monocle calibrate-confidence --manifest eval/calibration.yaml --set train --out config/calibration.yaml
  # never by hand. Relative to this file's folder. Needed by calibrated and
  # fused; after changing an agent or its parameters, run that again.
  calibration: calibration.yaml

  # 0..1: how much higher a challenger's confidence x weight must be to take
  # over from the agent that currently wins, so the choice does not flicker.
  hysteresis: 0.05

  # 1..64: worker threads the agents run on.
  threads: 2

  # 0..64: threads each OpenCV call inside an agent may use. 1 keeps it on
  # the agent's worker (docs/performance.md, "OpenCV's threads"); 0 lets
  # OpenCV use its own pool over every core.
  opencv_threads: 1

  # 1..1000: consecutive failures after which an agent is quarantined (no
  # longer called) while the others carry on.
  quarantine_after: 5

  # trace | debug | info | warn | error | off. info also shows the plugins
  # loaded and every agent parameter left at its default.
  log_level: warn

# The camera, for every agent that measures in metres (docs/ontology.md,
# section 'camera'). Without it the agents cannot say how far anything is:
# they fall back to their image cues. Set it for your robot, for example:
# camera:
#   height_m: 0.30      # optical centre above the floor, metres
#   hfov_deg: 62.2      # horizontal field of view (or fx, fy, cx, cy from a calibration)
#   pitch_deg: -5       # mounting pitch, used when no IMU or --pitch gives one

# What "in the way" means, for every agent and for the decision: an obstacle
# nearer than distance_m along the path, or reached sooner than ttc_s
# (0 = distance only). These are the defaults.
danger:
  distance_m: 1.0
  ttc_s: 2.0

# The agents to run, by the id their plugin declares (`monocle plugins` lists
# the ids found and each agent's parameters). For each agent:
#   enabled: true | false       default true; a disabled agent needs no plugin
#   weight:  0..100             default 1; multiplies the agent's confidence
#   period:  {min: 1, max: 10}  default; full estimation every min..max
#                               frames (1 <= min <= max <= 1000), nearer min
#                               when the agent is confident
#   params:  {name: value}      the agent's own parameters; any left out take
#                               the agent's default, which is logged at start
agents:
  # Tracks feature points between frames; confident where the image has many
  # edges (paper: confidence grows with gradient magnitude).
  optical_flow:
    enabled: true
    weight: 1.0
    period: {min: 1, max: 10}
    params:
      # per_object (default): the flow field split into expanding regions,
      # the one on the path that is reached soonest reported; robust_fit: one
      # RANSAC similarity fit of the whole field; per_vector_centre: the
      # paper's method. Obstacle by the danger rule every agent shares.
      ttc_method: per_object

  # Compares local appearance (Shannon entropy) to spot a near obstacle;
  # confident on plain scenes such as a wall in front of the camera.
  appearance_variation:
    enabled: true
    weight: 1.0
    period: {min: 1, max: 10}
    params:
      entropy_threshold_bits: 3.0  # central entropy below this = close plain obstacle

  # Segments the floor; confident when the camera points down at it.
  floor_detection:
    enabled: true
    weight: 1.0
    period: {min: 1, max: 10}
    params: {}

  # Learns from the others (self-supervised): pairs their confident distances
  # (the host's "distance" messages) with the look of the frame they are
  # about, and answers from appearance alone where they cannot. Says nothing
  # until it has learnt min_samples; keeps what it learnt across runs with
  # `monocle run --learned-state DIR`. Disabled: on the generated report
  # split it does not improve the decisions (docs/results.md, "Agents that
  # teach each other"); docs/agents-appearance-distance.md has every parameter.
  appearance_distance:
    enabled: false
    weight: 1.0
    period: {min: 1, max: 10}
    params:
      teachers: optical_flow,floor_detection,appearance_variation  # whose distances it learns
      teacher_confidence: 0.6  # least teacher confidence for its distance to be learnt
      min_samples: 30          # labels learnt before it says anything
      memory_size: 2000        # exemplars kept (a full memory replaces the nearest)
