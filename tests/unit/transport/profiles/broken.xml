<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test fixture: not well-formed (a closing tag is missing). The bus must refuse it. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="vfleet_test_broken">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
    </participant>
  </profiles>
</dds>
