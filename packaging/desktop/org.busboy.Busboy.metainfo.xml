<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.busboy.Busboy</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>busboy</name>
  <summary>Operator console and digital twin for a table-clearing robot cell</summary>
  <description>
    <p>
      busboy drives a UR5 arm with a Robotiq 2F-85 gripper under an overhead RealSense D455
      camera that clears cups, bowls and utensils from a table into a bin in few trips, by
      stacking dishes and grasping several objects at once.
    </p>
    <p>
      The console shows the live camera with the detected tableware drawn over it and a 3D twin
      of the cell. The operator chooses a policy, steps through the plan one action at a time or
      approves each action, and every run is logged with its objects per trip, time and failures.
      It runs out of the box on the simulated cell and drives a real UR5 and gripper over their own
      protocols. busboy-eval evaluates policies in batch, headless.
    </p>
  </description>
  <launchable type="desktop-id">org.busboy.Busboy.desktop</launchable>
  <provides>
    <binary>busboy</binary>
    <binary>busboy-eval</binary>
    <binary>busboy-ursim</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-16"/>
  </releases>
</component>
