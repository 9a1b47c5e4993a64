<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent><groupId>org.tafbm</groupId><artifactId>tafbm-parent</artifactId><version>0.1.0-SNAPSHOT</version></parent>
  <artifactId>tafbm-geotools</artifactId>
  <name>tafbm-geotools</name>
  <description>tafbm:Morph, a GeoTools / GeoServer rendering transformation drawing building footprints morphed
    between two map scales with TAFBM. `mvn package` also builds the GeoServer plugin zip.</description>

  <properties>
    <plugin.zip.name>tafbm-geoserver-plugin-${project.version}</plugin.zip.name>
  </properties>

  <dependencies>
    <dependency><groupId>org.tafbm</groupId><artifactId>tafbm-core</artifactId></dependency>

    <!-- GeoTools 33.1 (what GeoServer 2.27.x ships) through Apache Sedona's Maven Central bundle: provided, so it
         never enters the plugin zip. It embeds guava, slf4j, hsqldb etc. unrelocated: keep it off tafbm-core. -->
    <dependency><groupId>org.datasyslab</groupId><artifactId>geotools-wrapper</artifactId><scope>provided</scope></dependency>

    <dependency><groupId>org.junit.jupiter</groupId><artifactId>junit-jupiter</artifactId><scope>test</scope></dependency>
    <dependency><groupId>org.assertj</groupId><artifactId>assertj-core</artifactId><scope>test</scope></dependency>
    <!-- libraries GeoTools 33.1 references that the wrapper leaves out: on the test class path so SPI scans
         (CRS factories, functions, processes) are clean -->
    <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-core</artifactId><version>2.18.2</version><scope>test</scope></dependency>
    <dependency><groupId>org.apache.commons</groupId><artifactId>commons-lang3</artifactId><version>3.17.0</version><scope>test</scope></dependency>
    <dependency><groupId>org.apache.commons</groupId><artifactId>commons-text</artifactId><version>1.13.0</version><scope>test</scope></dependency>
    <dependency><groupId>commons-pool</groupId><artifactId>commons-pool</artifactId><version>1.5.4</version><scope>test</scope></dependency>
    <dependency><groupId>net.sf.geographiclib</groupId><artifactId>GeographicLib-Java</artifactId><version>1.49</version><scope>test</scope></dependency>
  </dependencies>

  <build>
    <testResources>
      <!-- the bundled real data (data/ at the project's root) as /nls-helsinki/..., and the example SLD files
           shipped in docs/sld as /sld/... : the tests parse exactly the files users get -->
      <testResource><directory>${project.basedir}/../data</directory></testResource>
      <testResource><directory>${project.basedir}/docs</directory><includes><include>sld/**</include></includes></testResource>
    </testResources>
    <plugins>
      <!-- the GeoServer plugin: target/tafbm-geoserver-plugin-<version>.zip with the jars for WEB-INF/lib -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId><artifactId>maven-assembly-plugin</artifactId>
        <executions>
          <execution>
            <id>geoserver-plugin</id><phase>package</phase><goals><goal>single</goal></goals>
            <configuration>
              <descriptors><descriptor>src/assembly/geoserver-plugin.xml</descriptor></descriptors>
              <finalName>${plugin.zip.name}</finalName>
              <appendAssemblyId>false</appendAssemblyId>
              <attach>false</attach>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- fails the build unless the zip holds exactly the jars GeoServer lacks: tafbm-core and tafbm-geotools.
           GeoServer ships GeoTools, JTS, guava, slf4j...; a second copy in WEB-INF/lib breaks class loading.
           A new runtime dependency therefore fails here until it is either excluded in the assembly descriptor
           or allowed below on purpose. Runs in `package`, after the assembly (declared after it). -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId><artifactId>maven-antrun-plugin</artifactId><version>3.1.0</version>
        <executions>
          <execution>
            <id>check-geoserver-plugin</id><phase>package</phase><goals><goal>run</goal></goals>
            <configuration>
              <target>
                <property name="zip" value="${project.build.directory}/${plugin.zip.name}.zip"/>
                <property name="unzipped" value="${project.build.directory}/plugin-zip-check"/>
                <fail message="The plugin zip ${zip} was not built">
                  <condition><not><available file="${zip}"/></not></condition>
                </fail>
                <delete dir="${unzipped}" quiet="true"/>
                <unzip src="${zip}" dest="${unzipped}"/>
                <fileset id="jars.unexpected" dir="${unzipped}" includes="**/*.jar">
                  <exclude name="tafbm-core-${project.version}.jar"/>
                  <exclude name="tafbm-geotools-${project.version}.jar"/>
                </fileset>
                <pathconvert refid="jars.unexpected" property="jars.unexpected.list" pathsep=", ">
                  <flattenmapper/>
                </pathconvert>
                <fail message="The GeoServer plugin zip holds jars it must not (GeoServer ships GeoTools, JTS, guava, slf4j; anything else must be allowed in tafbm-geotools/pom.xml on purpose): ${jars.unexpected.list}">
                  <condition><resourcecount refid="jars.unexpected" when="greater" count="0"/></condition>
                </fail>
                <fail message="The GeoServer plugin zip lacks tafbm-core-${project.version}.jar">
                  <condition><not><available file="${unzipped}/tafbm-core-${project.version}.jar"/></not></condition>
                </fail>
                <fail message="The GeoServer plugin zip lacks tafbm-geotools-${project.version}.jar">
                  <condition><not><available file="${unzipped}/tafbm-geotools-${project.version}.jar"/></not></condition>
                </fail>
                <echo message="GeoServer plugin zip checked: ${zip} holds tafbm-core and tafbm-geotools only"/>
              </target>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
