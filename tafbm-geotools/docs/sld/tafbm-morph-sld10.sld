<?xml version="1.0" encoding="UTF-8"?>
<!--
  tafbm:Morph in SLD 1.0 (GeoServer's vendor <Transformation> element).
  The layer has two geometry attributes: geom (detailed footprint a, the default geometry) and
  geom_50k (generalized footprint b). At 1:10,000 and larger scales a is drawn, at 1:50,000 and smaller b,
  in between the TAFBM morph with g linear in the scale denominator (eq. 14 of Li, Li & Xie 2017).
  mapping is left out here: 'linear' is the default.
-->
<StyledLayerDescriptor version="1.0.0"
    xmlns="http://www.opengis.net/sld"
    xmlns:ogc="http://www.opengis.net/ogc"
    xmlns:xlink="http://www.w3.org/1999/xlink"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    xsi:schemaLocation="http://www.opengis.net/sld http://schemas.opengis.net/sld/1.0.0/StyledLayerDescriptor.xsd">
  <NamedLayer>
    <Name>buildings_morph</Name>
    <UserStyle>
      <Title>Buildings morphed between 1:10,000 and 1:50,000 (TAFBM)</Title>
      <FeatureTypeStyle>
        <Transformation>
          <ogc:Function name="tafbm:Morph">
            <ogc:Function name="parameter">
              <ogc:Literal>data</ogc:Literal>
            </ogc:Function>
            <ogc:Function name="parameter">
              <ogc:Literal>detailedGeometry</ogc:Literal>
              <ogc:Literal>geom</ogc:Literal>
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
          </ogc:Function>
        </Transformation>
        <Rule>
          <PolygonSymbolizer>
            <Fill>
              <CssParameter name="fill">#d9b38c</CssParameter>
            </Fill>
            <Stroke>
              <CssParameter name="stroke">#6b4f33</CssParameter>
              <CssParameter name="stroke-width">0.5</CssParameter>
            </Stroke>
          </PolygonSymbolizer>
        </Rule>
      </FeatureTypeStyle>
    </UserStyle>
  </NamedLayer>
</StyledLayerDescriptor>
