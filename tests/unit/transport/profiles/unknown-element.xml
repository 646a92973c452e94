<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test fixture: well-formed XML that Fast DDS's schema rejects (a misspelt element). The bus must refuse it. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="vfleet_test_unknown_element">
      <rtps>
        <useBuiltinTransport>false</useBuiltinTransport>
      </rtps>
    </participant>
  </profiles>
</dds>
