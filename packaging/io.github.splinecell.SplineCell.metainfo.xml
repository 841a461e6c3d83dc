<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.splinecell.SplineCell</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>SplineCell</name>
  <summary>Calibrate, tune and run a robotic splined shaft-hole assembly cell</summary>
  <description>
    <p>
      SplineCell runs and calibrates a robotic cell that assembles splined shafts into splined
      holes with a six-axis strain-gauge wrist sensor, a passive compliance device and a learning
      algorithm. Technicians calibrate the sensor, engineers tune the force discretisation and the
      learning, operators run production.
    </p>
    <p>
      It works on a built-in simulated cell with no hardware, or on a real cell over serial ports.
    </p>
  </description>
  <launchable type="desktop-id">io.github.splinecell.SplineCell.desktop</launchable>
  <url type="homepage">https://splinecell.invalid</url>
  <developer_name>SplineCell maintainers</developer_name>
  <provides>
    <binary>splinecell</binary>
    <binary>splinecell-cli</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-12"/>
  </releases>
</component>
