<PlusConfiguration version="2.1">
  <!-- The magneto-optic setup of Feuerstein et al. 2008 for PlusServer: an Ascension 3D Guidance
       tracker with the shaft and tip sensors of the laparoscopic ultrasound transducer, an NDI
       Polaris with five marker bodies, and two frame grabbers (ultrasound, laparoscope).
       Serial ports, ROM files and grabber indices depend on the machine: adjust them. -->
  <DataCollection StartupDelaySec="1.0">
    <DeviceSet
      Name="EMTrust: Ascension 3DG (shaft, tip) + NDI Polaris (5 bodies) + ultrasound and laparoscope video"
      Description="Hybrid magneto-optic tracking of a flexible laparoscopic ultrasound transducer, served to EMTrust over OpenIGTLink." />

    <Device Id="EmTrackerDevice" Type="Ascension3DG" AcquisitionRate="40" LocalTimeOffsetSec="0.0"
            FilterAcWideNotch="1" ToolReferenceFrame="EmTracker">
      <DataSources>
        <DataSource Type="Tool" Id="Shaft" PortName="0" />
        <DataSource Type="Tool" Id="Tip" PortName="1" />
      </DataSources>
      <OutputChannels>
        <OutputChannel Id="EmTrackerStream">
          <DataSource Id="Shaft" />
          <DataSource Id="Tip" />
        </OutputChannel>
      </OutputChannels>
    </Device>

    <Device Id="OpticalTrackerDevice" Type="PolarisTracker" SerialPort="1" BaudRate="115200"
            AcquisitionRate="20" LocalTimeOffsetSec="0.0" ToolReferenceFrame="Tracker">
      <DataSources>
        <DataSource Type="Tool" Id="ShaftBody" RomFile="EMTrust/ShaftBody.rom" />
        <DataSource Type="Tool" Id="EmBody" RomFile="EMTrust/EmBody.rom" />
        <DataSource Type="Tool" Id="LapBody" RomFile="EMTrust/LapBody.rom" />
        <DataSource Type="Tool" Id="Telescope" RomFile="EMTrust/Telescope.rom" />
        <DataSource Type="Tool" Id="TipBody" RomFile="EMTrust/TipBody.rom" />
      </DataSources>
      <OutputChannels>
        <OutputChannel Id="OpticalTrackerStream">
          <DataSource Id="ShaftBody" />
          <DataSource Id="EmBody" />
          <DataSource Id="LapBody" />
          <DataSource Id="Telescope" />
          <DataSource Id="TipBody" />
        </OutputChannel>
      </OutputChannels>
    </Device>

    <!-- The ultrasound system's video output through an Epiphan grabber. -->
    <Device Id="UltrasoundVideoDevice" Type="Epiphan" AcquisitionRate="25" LocalTimeOffsetSec="0.0">
      <DataSources>
        <DataSource Type="Video" Id="UltrasoundVideo" PortUsImageOrientation="MF" />
      </DataSources>
      <OutputChannels>
        <OutputChannel Id="UltrasoundVideoStream" VideoDataSourceId="UltrasoundVideo" />
      </OutputChannels>
    </Device>

    <!-- The laparoscope camera through a Media Foundation capture card. -->
    <Device Id="LaparoscopeVideoDevice" Type="MmfVideo" CaptureDeviceId="0" AcquisitionRate="25"
            LocalTimeOffsetSec="0.0">
      <DataSources>
        <DataSource Type="Video" Id="LaparoscopeVideo" PortUsImageOrientation="MF" />
      </DataSources>
      <OutputChannels>
        <OutputChannel Id="LaparoscopeVideoStream" VideoDataSourceId="LaparoscopeVideo" />
      </OutputChannels>
    </Device>

    <!-- One stream per video, each with every pose: a PLUS output channel carries one image. -->
    <Device Id="TrackedUltrasoundDevice" Type="VirtualMixer">
      <InputChannels>
        <InputChannel Id="EmTrackerStream" />
        <InputChannel Id="OpticalTrackerStream" />
        <InputChannel Id="UltrasoundVideoStream" />
      </InputChannels>
      <OutputChannels>
        <OutputChannel Id="TrackedUltrasoundStream" />
      </OutputChannels>
    </Device>
    <Device Id="TrackedLaparoscopeDevice" Type="VirtualMixer">
      <InputChannels>
        <InputChannel Id="EmTrackerStream" />
        <InputChannel Id="OpticalTrackerStream" />
        <InputChannel Id="LaparoscopeVideoStream" />
      </InputChannels>
      <OutputChannels>
        <OutputChannel Id="TrackedLaparoscopeStream" />
      </OutputChannels>
    </Device>
  </DataCollection>

  <!-- EMTrust's stream: all seven poses and the B-scan, in its own pixel frame (EMTrust places
       it with its ultrasound calibration, ImageToTip). -->
  <PlusOpenIGTLinkServer ListeningPort="18944" SendValidTransformsOnly="true"
                         OutputChannelId="TrackedUltrasoundStream">
    <DefaultClientInfo>
      <MessageTypes>
        <Message Type="TRANSFORM" />
        <Message Type="IMAGE" />
      </MessageTypes>
      <TransformNames>
        <Transform Name="ShaftBodyToTracker" />
        <Transform Name="EmBodyToTracker" />
        <Transform Name="LapBodyToTracker" />
        <Transform Name="TelescopeToTracker" />
        <Transform Name="TipBodyToTracker" />
        <Transform Name="ShaftToEmTracker" />
        <Transform Name="TipToEmTracker" />
      </TransformNames>
      <ImageNames>
        <Image Name="Image" EmbeddedTransformToFrame="Image" />
      </ImageNames>
    </DefaultClientInfo>
  </PlusOpenIGTLinkServer>

  <!-- The laparoscope video, in its own pixel frame, on the next port. -->
  <PlusOpenIGTLinkServer ListeningPort="18945" SendValidTransformsOnly="true"
                         OutputChannelId="TrackedLaparoscopeStream">
    <DefaultClientInfo>
      <MessageTypes>
        <Message Type="IMAGE" />
      </MessageTypes>
      <ImageNames>
        <Image Name="Video" EmbeddedTransformToFrame="Video" />
      </ImageNames>
    </DefaultClientInfo>
  </PlusOpenIGTLinkServer>
</PlusConfiguration>
