# An Open Job Description job template (specification 2023-09) that renders a frame range with
# glint, one task per frame. Submit it with the OpenJD CLI or Deadline Cloud, e.g.
#   openjd run tools/openjd/glint-job.yaml -p SceneFile=/shots/a/shot.yaml \
#       -p OutputFile=/shots/a/render/beauty.####.exr -p Frames=1-100
# Each task prints openjd_progress / openjd_status / openjd_fail lines (--progress openjd), which
# the OpenJD session runtime reads from stdout; success is glint's exit code (README "Exit
# codes"). --skip-existing and --resume make a re-run of a failed or cancelled task finish only
# what is missing. SceneFile and OutputFile are PATH parameters so that a farm's path mapping
# rules apply to them.
specificationVersion: jobtemplate-2023-09
name: "glint: {{RawParam.SceneFile}} frames {{Param.Frames}}"
description: Renders a frame range of a glint scene, one task per frame.
parameterDefinitions:
  - name: SceneFile
    type: PATH
    objectType: FILE
    dataFlow: IN
    description: The scene to render (YAML, JSON, glTF or POV-Ray).
  - name: OutputFile
    type: PATH
    objectType: FILE
    dataFlow: OUT
    description: "The output image; #### (or %04d) is replaced by the frame number."
  - name: Frames
    type: STRING
    default: "1-10"
    description: The frames, as an OpenJD range expression (1-10, 1-100:2, 1,5,9).
  - name: GlintExecutable
    type: STRING
    default: glint
    description: The glint binary (a name on PATH or an absolute path).
  - name: Threads
    type: INT
    default: 0
    minValue: 0
    description: Render threads; 0 = the CPUs the scheduler gave the task.
steps:
  - name: Render
    parameterSpace:
      taskParameterDefinitions:
        - name: Frame
          type: INT
          range: "{{Param.Frames}}"
    script:
      actions:
        onRun:
          command: "{{Param.GlintExecutable}}"
          args:
            - render
            - "{{Param.SceneFile}}"
            - --frame
            - "{{Task.Param.Frame}}"
            - --threads
            - "{{Param.Threads}}"
            - -o
            - "{{Param.OutputFile}}"
            - --progress
            - openjd
            - --skip-existing
            - --resume
          cancelation:
            # glint stops at its next tile on SIGTERM and removes its temporary files.
            mode: NOTIFY_THEN_TERMINATE
            notifyPeriodInSeconds: 30
