"""Several envs as one SB3 ``VecEnv``, and one env in a worker process.

- :func:`~sumo_rl_drive.vector.batched.make_vec_env`: :class:`~.batched.BatchedVecEnv` steps
  blocks of envs (:mod:`.block`), one in this process and one per worker process, observations
  in shared memory;
- :class:`~sumo_rl_drive.vector.worker_env.WorkerEnv`: a whole env in a worker process behind
  gymnasium's API;
- :class:`~sumo_rl_drive.vector.parameter_sharing.ParameterSharingVecEnv`: the cars of a
  multi-agent env as the slots of one ``VecEnv`` (one shared policy).
"""
