<?xml version="1.0" encoding="UTF-8"?>
<!-- The GeoServer plugin: unzip into GeoServer's WEB-INF/lib (see docs/geoserver.md). Runtime dependencies go in,
     except those GeoServer already ships (JTS; GeoTools is `provided` and never here). The build's antrun check
     (pom.xml) fails if anything beyond tafbm-core and tafbm-geotools appears. -->
<assembly xmlns="http://maven.apache.org/ASSEMBLY/2.2.0"
          xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
          xsi:schemaLocation="http://maven.apache.org/ASSEMBLY/2.2.0 https://maven.apache.org/xsd/assembly-2.2.0.xsd">
  <id>geoserver-plugin</id>
  <formats><format>zip</format></formats>
  <includeBaseDirectory>false</includeBaseDirectory>
  <dependencySets>
    <dependencySet>
      <outputDirectory>/</outputDirectory>
      <useProjectArtifact>true</useProjectArtifact>
      <scope>runtime</scope>
      <excludes>
        <exclude>org.locationtech.jts:*</exclude>
      </excludes>
    </dependencySet>
  </dependencySets>
  <fileSets>
    <fileSet>
      <directory>${project.basedir}/docs/sld</directory>
      <outputDirectory>sld</outputDirectory>
    </fileSet>
  </fileSets>
  <files>
    <file><source>${project.basedir}/../docs/geoserver.md</source><outputDirectory>/</outputDirectory><destName>README-geoserver.md</destName></file>
    <file><source>${project.basedir}/../LICENSE</source><outputDirectory>/</outputDirectory></file>
  </files>
</assembly>
