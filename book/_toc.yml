# Chapters in the paper's order; paths are relative to the repository root.
format: jb-book
root: book/intro
parts:
  - caption: The paper, chapter by chapter
    chapters:
      - file: notebooks/00_introduction
      - file: notebooks/01_inverse_kinematics
      - file: notebooks/02_statics_workspace
      - file: notebooks/03_velocity_analysis
      - file: notebooks/04_parametric_design
      - file: notebooks/05_system_identification
      - file: notebooks/06_controllers
      - file: notebooks/07_synchronisation_trajectories
      - file: notebooks/08_results
      - file: notebooks/09_conclusions
  - caption: Reference
    chapters:
      - file: book/api/index
        sections:
          - file: book/api/model
          - file: book/api/sizing
          - file: book/api/identification
          - file: book/api/control
          - file: book/api/motion
          - file: book/api/report
          - file: book/api/video
          - file: book/api/paper
          - file: book/api/interactive
  - caption: Back matter
    chapters:
      - file: book/bibliography
