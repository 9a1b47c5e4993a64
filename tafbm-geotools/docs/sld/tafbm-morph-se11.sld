<?xml version="1.0" encoding="UTF-8"?>
<!--
  tafbm:Morph in SLD 1.1 / Symbology Encoding 1.1. Same layer as the SLD 1.0 example (geom = detailed
  footprint a, geom_50k = generalized footprint b); here g is linear in log(scale) ('log' mapping), so the
  morph advances evenly per web-map zoom level; detailedGeometry is left out (a is the default geometry) and
  the angle tolerance delta is written out at its default, 20 degrees (matchRadius: relative default).
-->
<StyledLayerDescriptor version="1.1.0"
    xmlns="http://www.opengis.net/sld"
    xmlns:se="http://www.opengis.net/se"
    xmlns:ogc="http://www.opengis.net/ogc"
    xmlns:xlink="http://www.w3.org/1999/xlink"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    xsi:schemaLocation="http://www.opengis.net/sld http://schemas.opengis.net/sld/1.1.0/StyledLayerDescriptor.xsd">
  <NamedLayer>
    <se:Name>buildings_morph</se:Name>
    <UserStyle>
      <se:Name>buildings_morph_log</se:Name>
      <se:FeatureTypeStyle>
        <se:Transformation>
          <ogc:Function name="tafbm:Morph">
            <ogc:Function name="parameter">
              <ogc:Literal>data</ogc:Literal>
            </ogc:Function>
            <ogc:Function name="parameter">
              <ogc:Literal>generalizedGeometry</ogc:Literal>
              <ogc:Literal>geom_50k</ogc:Literal>
            </ogc:Function>
            <ogc:Function name="parameter">
              <ogc:Literal>scaleDenominator</ogc:Literal>
              <ogc:Function name="env">
                <ogc:Literal>wms_scale_denominator</ogc:Literal>
              </ogc:Function>
            </ogc:Function>
            <ogc:Function name="parameter">
              <ogc:Literal>detailedScale</ogc:Literal>
              <ogc:Literal>10000</ogc:Literal>
            </ogc:Function>
            <ogc:Function name="parameter">
              <ogc:Literal>generalizedScale</ogc:Literal>
              <ogc:Literal>50000</ogc:Literal>
            </ogc:Function>
            <ogc:Function name="parameter">
              <ogc:Literal>mapping</ogc:Literal>
              <ogc:Literal>log</ogc:Literal>
            </ogc:Function>
            <ogc:Function name="parameter">
              <ogc:Literal>angleTolerance</ogc:Literal>
              <ogc:Literal>20</ogc:Literal>
            </ogc:Function>
          </ogc:Function>
        </se:Transformation>
        <se:Rule>
          <se:PolygonSymbolizer>
            <se:Fill>
              <se:SvgParameter name="fill">#d9b38c</se:SvgParameter>
            </se:Fill>
            <se:Stroke>
              <se:SvgParameter name="stroke">#6b4f33</se:SvgParameter>
              <se:SvgParameter name="stroke-width">0.5</se:SvgParameter>
            </se:Stroke>
          </se:PolygonSymbolizer>
        </se:Rule>
      </se:FeatureTypeStyle>
    </UserStyle>
  </NamedLayer>
</StyledLayerDescriptor>
